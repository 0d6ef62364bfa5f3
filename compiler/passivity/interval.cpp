#include "passivity/interval.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <numbers>

namespace bondc::passivity {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Below this magnitude the error term of a product or quotient may itself
// underflow, so the result is widened without asking.
constexpr double kTiny = 0x1p-968;
// pi/2 rounded up: the double nearest pi/2 is below it.
const double kHalfPiUp = std::nextafter(std::numbers::pi / 2, kInf);

double next_down(double x) { return std::nextafter(x, -kInf); }
double next_up(double x) { return std::nextafter(x, kInf); }

double widen_down(double x) {
  for (int k = 0; k < kLibmUlps; ++k) x = next_down(x);
  return x;
}
double widen_up(double x) {
  for (int k = 0; k < kLibmUlps; ++k) x = next_up(x);
  return x;
}

// a + b rounded towards -inf (down) or +inf (up). The rounding error of a
// finite sum is exact by Knuth's TwoSum.
double sum_error(double a, double b, double s) {
  double bb = s - a;
  return (a - (s - bb)) + (b - bb);
}
double add_down(double a, double b) {
  double s = a + b;
  if (std::isinf(s)) return std::isinf(a) || std::isinf(b) || s < 0 ? s : DBL_MAX;
  return sum_error(a, b, s) < 0 ? next_down(s) : s;
}
double add_up(double a, double b) {
  double s = a + b;
  if (std::isinf(s)) return std::isinf(a) || std::isinf(b) || s > 0 ? s : -DBL_MAX;
  return sum_error(a, b, s) > 0 ? next_up(s) : s;
}

// a * b rounded down or up, with 0 * inf = 0 (an infinite end stands for
// an unbounded side, and 0 times any real is 0). The error of a product is
// exact by fma unless the result is tiny.
double mul_round(double a, double b, bool up) {
  if (a == 0 || b == 0) return 0;
  double p = a * b;
  if (std::isinf(a) || std::isinf(b)) return p;
  if (std::isinf(p)) return up ? (p < 0 ? -DBL_MAX : p) : (p > 0 ? DBL_MAX : p);
  if (std::abs(p) < kTiny) return up ? next_up(p) : next_down(p);
  double err = std::fma(a, b, -p);
  if (up) return err > 0 ? next_up(p) : p;
  return err < 0 ? next_down(p) : p;
}

// 1/x rounded down or up; 1/inf = 0.
double recip_round(double x, bool up) {
  if (std::isinf(x)) return 0;
  double q = 1 / x;
  if (std::isinf(q)) return up ? (q < 0 ? -DBL_MAX : q) : (q > 0 ? DBL_MAX : q);
  if (std::abs(q) < kTiny) return up ? next_up(q) : next_down(q);
  double r = std::fma(-q, x, 1.0);  // exact: 1 - q x, so 1/x - q = r / x
  bool above = r != 0 && (r > 0) == (x > 0);  // 1/x > q
  if (up) return above ? next_up(q) : q;
  return r != 0 && !above ? next_down(q) : q;
}

double sqrt_round(double x, bool up) {
  double s = std::sqrt(x);
  if (std::isinf(s) || s == 0) return s;
  if (x < kTiny) return up ? next_up(s) : next_down(s);
  double r = std::fma(-s, s, x);  // exact: x - s^2, the sign of sqrt(x) - s
  if (up) return r > 0 ? next_up(s) : s;
  return r < 0 ? next_down(s) : s;
}

// x^n for x >= 0 by repeated squaring, every product rounded the same way.
double pow_round(double x, long n, bool up) {
  double result = 1, base = x;
  for (long k = n; k > 0; k >>= 1) {
    if (k & 1) result = mul_round(result, base, up);
    if (k > 1) base = mul_round(base, base, up);
  }
  return result;
}

// An odd function's interval keeps the sign of its argument.
Interval keep_sign(Interval r, const Interval& arg) {
  if (arg.lo >= 0) r.lo = std::max(r.lo, 0.0);
  if (arg.hi <= 0) r.hi = std::min(r.hi, 0.0);
  return r;
}

}  // namespace

Interval Interval::entire() { return {-kInf, kInf}; }
Interval Interval::around(double approx) { return {next_down(next_down(approx)), next_up(next_up(approx))}; }
double Interval::magnitude() const { return std::max(-lo, hi); }
Interval Interval::meet(const Interval& o) const { return {std::max(lo, o.lo), std::min(hi, o.hi)}; }

Interval operator+(const Interval& a, const Interval& b) { return {add_down(a.lo, b.lo), add_up(a.hi, b.hi)}; }
Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }
Interval operator-(const Interval& a, const Interval& b) { return a + -b; }

Interval operator*(const Interval& a, const Interval& b) {
  const double ends[2][2] = {{a.lo, a.hi}, {b.lo, b.hi}};
  Interval r{kInf, -kInf};
  for (double x : ends[0])
    for (double y : ends[1]) {
      r.lo = std::min(r.lo, mul_round(x, y, false));
      r.hi = std::max(r.hi, mul_round(x, y, true));
    }
  return r;
}

Interval reciprocal(const Interval& a) { return {recip_round(a.hi, false), recip_round(a.lo, true)}; }

Interval power(const Interval& a, long n) {
  if (n == 0) return Interval::point(1);
  if (n % 2 == 0) {
    if (a.contains_zero()) return {0, pow_round(a.magnitude(), n, true)};
    if (a.lo > 0) return {pow_round(a.lo, n, false), pow_round(a.hi, n, true)};
    return {pow_round(-a.hi, n, false), pow_round(-a.lo, n, true)};
  }
  auto odd = [n](double x, bool up) { return x >= 0 ? pow_round(x, n, up) : -pow_round(-x, n, !up); };
  return {odd(a.lo, false), odd(a.hi, true)};
}

Interval sqrt(const Interval& a) { return {sqrt_round(std::max(a.lo, 0.0), false), sqrt_round(a.hi, true)}; }

Interval real_power(const Interval& a, const Interval& p) {
  // x^p is monotone in x for a fixed p and in p for a fixed x: the extremes
  // are at the corners.
  Interval r{kInf, -kInf};
  for (double x : {std::max(a.lo, 0.0), a.hi})
    for (double y : {p.lo, p.hi}) {
      double v = std::pow(x, y);
      r.lo = std::min(r.lo, v);
      r.hi = std::max(r.hi, v);
    }
  return {std::max(widen_down(r.lo), 0.0), widen_up(r.hi)};
}

Interval abs(const Interval& a) {
  if (a.contains_zero()) return {0, a.magnitude()};
  return a.lo > 0 ? a : -a;
}

Interval exp(const Interval& a) { return {std::max(widen_down(std::exp(a.lo)), 0.0), widen_up(std::exp(a.hi))}; }
Interval log(const Interval& a) { return {widen_down(std::log(a.lo)), widen_up(std::log(a.hi))}; }

Interval tanh(const Interval& a) {
  return keep_sign({std::max(widen_down(std::tanh(a.lo)), -1.0), std::min(widen_up(std::tanh(a.hi)), 1.0)}, a);
}

Interval atan(const Interval& a) {
  return keep_sign(
      {std::max(widen_down(std::atan(a.lo)), -kHalfPiUp), std::min(widen_up(std::atan(a.hi)), kHalfPiUp)}, a);
}

Interval sign(const Interval& a) {
  return {a.lo > 0 ? 1.0 : a.lo >= 0 ? 0.0 : -1.0, a.hi < 0 ? -1.0 : a.hi <= 0 ? 0.0 : 1.0};
}

Interval min(const Interval& a, const Interval& b) { return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)}; }
Interval max(const Interval& a, const Interval& b) { return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)}; }

}  // namespace bondc::passivity
