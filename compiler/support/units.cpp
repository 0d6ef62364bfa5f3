#include "support/units.h"

#include <climits>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <numeric>
#include <utility>

namespace bondc {

Rational Rational::of(long n, long d) {
  // An operand that is invalid, or a value whose negation overflows, stays
  // invalid; operands within kMax keep every product below 2^42.
  if (d == 0 || n == LONG_MIN || d == LONG_MIN) return {0, 0};
  if (d < 0) n = -n, d = -d;
  long g = std::gcd(std::labs(n), d);
  n /= g;
  d /= g;
  if (std::labs(n) > kMax || d > kMax) return {0, 0};
  return {static_cast<int>(n), static_cast<int>(d)};
}

Rational Rational::twelfths(double x) {
  if (!std::isfinite(x) || std::abs(x) > double(kMax)) return {0, 0};
  return of(std::lround(x * 12.0), 12);
}

bool Unit::valid() const {
  for (const Rational& r : exp_)
    if (!r.valid()) return false;
  return true;
}

Unit Unit::base(Base b, Rational power) {
  Unit u;
  u.exp_[b] = power;
  return u;
}

Unit Unit::operator*(const Unit& o) const {
  Unit u;
  for (int i = 0; i < kBaseCount; ++i) u.exp_[i] = exp_[i] + o.exp_[i];
  return u;
}

Unit Unit::operator/(const Unit& o) const {
  Unit u;
  for (int i = 0; i < kBaseCount; ++i) u.exp_[i] = exp_[i] - o.exp_[i];
  return u;
}

Unit Unit::pow(Rational p) const {
  Unit u;
  for (int i = 0; i < kBaseCount; ++i) u.exp_[i] = exp_[i] * p;
  return u;
}

bool Unit::is_dimensionless() const {
  for (const Rational& r : exp_)
    if (!r.is_zero()) return false;
  return true;
}

namespace {

Unit make(int m, int kg, int s, int a = 0) {
  return Unit::base(Unit::kMetre, {m, 1}) * Unit::base(Unit::kKilogram, {kg, 1}) *
         Unit::base(Unit::kSecond, {s, 1}) * Unit::base(Unit::kAmpere, {a, 1});
}

struct NamedUnit {
  const char* symbol;
  double scale;
  Unit unit;
};

const std::array<NamedUnit, 29>& named_units() {
  static const std::array<NamedUnit, 29> table = {{
      {"N", 1, make(1, 1, -2)},       {"J", 1, make(2, 1, -2)},
      {"W", 1, make(2, 1, -3)},       {"V", 1, make(2, 1, -3, -1)},
      {"Ohm", 1, make(2, 1, -3, -2)}, {"Pa", 1, make(-1, 1, -2)},
      {"C", 1, make(0, 0, 1, 1)},     {"F", 1, make(-2, -1, 4, 2)},
      {"H", 1, make(2, 1, -2, -2)},   {"Wb", 1, make(2, 1, -2, -1)},
      {"S", 1, make(-2, -1, 3, 2)},   {"T", 1, make(0, 1, -2, -1)},
      {"Hz", 1, make(0, 0, -1)},      {"m", 1, make(1, 0, 0)},
      {"kg", 1, make(0, 1, 0)},       {"s", 1, make(0, 0, 1)},
      {"A", 1, make(0, 0, 0, 1)},     {"K", 1, Unit::base(Unit::kKelvin)},
      {"mol", 1, Unit::base(Unit::kMole)}, {"cd", 1, Unit::base(Unit::kCandela)},
      {"rad", 1, Unit{}},             {"g", 1e-3, make(0, 1, 0)},
      {"bar", 1e5, make(-1, 1, -2)},  {"L", 1e-3, make(3, 0, 0)},
      {"min", 60, make(0, 0, 1)},     {"h", 3600, make(0, 0, 1)},
      {"deg", std::numbers::pi / 180.0, Unit{}},  {"sr", 1, Unit{}},
      {"Nm", 1, make(2, 1, -2)},
  }};
  return table;
}

const NamedUnit* find_named(std::string_view symbol) {
  for (const NamedUnit& n : named_units())
    if (symbol == n.symbol) return &n;
  return nullptr;
}

std::string power_str(const char* sym, Rational p) {
  std::string s = sym;
  if (p == Rational{1, 1}) return s;
  s += '^';
  if (p.den == 1) return s + std::to_string(p.num);
  return s + "(" + std::to_string(p.num) + "/" + std::to_string(p.den) + ")";
}

}  // namespace

Unit Unit::watt() { return make(2, 1, -3); }
Unit Unit::joule() { return make(2, 1, -2); }
Unit Unit::second() { return make(0, 0, 1); }

std::string Unit::str() const {
  if (!valid()) return "(exponent out of range)";
  if (is_dimensionless()) return "1";
  // Named units first, in the table's order of preference (Hz is shown as 1/s).
  for (const NamedUnit& n : named_units()) {
    if (n.scale != 1.0 || n.unit.is_dimensionless() || std::string_view(n.symbol) == "Hz" ||
        std::string_view(n.symbol) == "Nm")
      continue;
    if (n.unit == *this) return n.symbol;
  }
  static const char* const kSymbols[kBaseCount] = {"m", "kg", "s", "A", "K", "mol", "cd"};
  static const int kOrder[kBaseCount] = {kKilogram, kMetre, kSecond, kAmpere, kKelvin, kMole, kCandela};
  std::string num, den;
  for (int i : kOrder) {
    Rational p = exp_[i];
    if (p.num > 0) num += (num.empty() ? "" : "*") + power_str(kSymbols[i], p);
    if (p.num < 0) den += (den.empty() ? "" : "*") + power_str(kSymbols[i], -p);
  }
  if (num.empty()) num = "1";
  if (den.empty()) return num;
  bool compound = den.find('*') != std::string::npos;
  return num + "/" + (compound ? "(" + den + ")" : den);
}

std::optional<ScaledUnit> lookup_unit_symbol(std::string_view symbol) {
  if (const NamedUnit* n = find_named(symbol)) return ScaledUnit{n->scale, n->unit};
  static const std::pair<char, double> kPrefixes[] = {
      {'G', 1e9}, {'M', 1e6}, {'k', 1e3}, {'c', 1e-2}, {'m', 1e-3}, {'u', 1e-6}, {'n', 1e-9}};
  if (symbol.size() < 2) return std::nullopt;
  for (auto [prefix, factor] : kPrefixes) {
    if (symbol[0] != prefix) continue;
    const NamedUnit* n = find_named(symbol.substr(1));
    // Prefixes on kg or on non-SI symbols (bar, min, h, deg) are not accepted.
    if (!n || n->scale != 1.0 || n->unit.is_dimensionless() || symbol.substr(1) == "kg" ||
        symbol.substr(1) == "Nm")
      continue;
    return ScaledUnit{factor, n->unit};
  }
  return std::nullopt;
}

}  // namespace bondc
