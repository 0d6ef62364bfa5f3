#include "codegen/cpp_expr_writer.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "symbolic/canonical.h"

namespace bondc::codegen {

using GiNaC::ex;

std::string double_literal(double v) {
  char buf[40];
  if (v == std::round(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

namespace {

bool is_leaf(const ex& e) { return GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e); }

std::string numeric_text(const GiNaC::numeric& n) {
  if (n.is_integer()) return double_literal(n.to_double());
  // Dyadic rationals (1/2, 3/4) are exact doubles; others stay quotients.
  GiNaC::numeric den = n.denom();
  bool dyadic = den.is_pos_integer() && (den.to_long() & (den.to_long() - 1)) == 0;
  if (n.is_rational() && dyadic) return double_literal(n.to_double());
  if (n.is_rational()) return "(" + double_literal(n.numer().to_double()) + " / " + double_literal(n.denom().to_double()) + ")";
  return double_literal(n.to_double());
}

}  // namespace

CppExprWriter::CppExprWriter(std::function<std::string(const GiNaC::symbol&)> symbol_text,
                             std::string temp_prefix)
    : symbol_text_(std::move(symbol_text)), temp_prefix_(std::move(temp_prefix)) {}

void CppExprWriter::count(const ex& e) {
  if (is_leaf(e)) return;
  if (++uses_[e] > 1) return;  // its children are counted once, with it
  for (std::size_t i = 0; i < e.nops(); ++i) count(e.op(i));
}

void CppExprWriter::assign(const std::string& target, const ex& value) {
  outputs_.emplace_back(target, value);
  count(value);
}

void CppExprWriter::ret(const ex& value) { assign("", value); }

std::string CppExprWriter::body(const std::string& indent) {
  temps_.clear();
  std::vector<std::string> lines;
  std::vector<std::string> assignments;
  for (const auto& [target, value] : outputs_) {
    std::string rhs = text(value, lines);
    assignments.push_back(target.empty() ? "return " + rhs + ";" : target + " = " + rhs + ";");
  }
  std::ostringstream out;
  for (const std::string& l : lines) out << indent << l << "\n";
  for (const std::string& a : assignments) out << indent << a << "\n";
  return out.str();
}

// The text of `e`, via a temporary when it is used more than once.
std::string CppExprWriter::text(const ex& e, std::vector<std::string>& lines) {
  if (is_leaf(e)) return print(e, lines);
  auto it = uses_.find(e);
  if (it == uses_.end() || it->second < 2) return print(e, lines);
  if (auto t = temps_.find(e); t != temps_.end()) return t->second;
  std::string def = print(e, lines);
  std::string name = temp_prefix_ + std::to_string(temps_.size());
  temps_.emplace(e, name);
  lines.push_back("const double " + name + " = " + def + ";");
  return name;
}

std::string CppExprWriter::print(const ex& e, std::vector<std::string>& lines) {
  auto operand = [&](const ex& x) {
    std::string s = text(x, lines);
    bool compound = GiNaC::is_a<GiNaC::add>(x) || GiNaC::is_a<GiNaC::mul>(x) ||
                    (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_negative());
    bool temp = temps_.count(x) > 0;
    return compound && !temp ? "(" + s + ")" : s;
  };
  if (GiNaC::is_a<GiNaC::numeric>(e)) return numeric_text(GiNaC::ex_to<GiNaC::numeric>(e));
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    std::string s = symbol_text_(GiNaC::ex_to<GiNaC::symbol>(e));
    if (s.empty()) {
      unbound_.push_back(GiNaC::ex_to<GiNaC::symbol>(e).get_name());
      return "0.0";
    }
    return s;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    std::string s;
    std::vector<ex> terms = symbolic::sorted_operands(e);
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const ex& term = terms[i];
      // a - b rather than a + -1*b.
      bool negative = GiNaC::is_a<GiNaC::mul>(term) && GiNaC::is_a<GiNaC::numeric>(term.op(term.nops() - 1)) &&
                      GiNaC::ex_to<GiNaC::numeric>(term.op(term.nops() - 1)).is_negative();
      negative = negative || (GiNaC::is_a<GiNaC::numeric>(term) && GiNaC::ex_to<GiNaC::numeric>(term).is_negative());
      std::string t = text(negative ? ex(-term) : term, lines);
      if (i == 0)
        s = negative ? "-" + (GiNaC::is_a<GiNaC::add>(-term) ? "(" + t + ")" : t) : t;
      else
        s += (negative ? " - " : " + ") + t;
    }
    return s;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    std::vector<std::string> num, den;
    for (const ex& f : symbolic::sorted_operands(e)) {
      // A reciprocal used in several places is computed once (a temporary
      // multiplies); one used once stays a division.
      auto shared = uses_.find(f);
      bool reciprocal = GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                        GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative();
      if (reciprocal && (shared == uses_.end() || shared->second < 2))
        den.push_back(operand(GiNaC::pow(f.op(0), -f.op(1))));
      else if (GiNaC::is_a<GiNaC::numeric>(f) && GiNaC::ex_to<GiNaC::numeric>(f).is_equal(-1))
        num.insert(num.begin(), "-1.0");
      else
        num.push_back(operand(f));
    }
    std::string s;
    for (std::size_t i = 0; i < num.size(); ++i) s += (i ? " * " : "") + num[i];
    if (num.empty()) s = "1.0";
    if (num.size() >= 1 && num[0] == "-1.0") s = num.size() == 1 ? "-1.0" : "-" + s.substr(7);
    if (den.size() == 1) s += " / " + den[0];
    if (den.size() > 1) {
      s += " / (";
      for (std::size_t i = 0; i < den.size(); ++i) s += (i ? " * " : "") + den[i];
      s += ")";
    }
    return s;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    ex base = e.op(0), expo = e.op(1);
    if (GiNaC::is_a<GiNaC::numeric>(expo)) {
      const auto& n = GiNaC::ex_to<GiNaC::numeric>(expo);
      if (n.is_integer() && n.is_positive() && n.to_int() <= 4) {
        std::string b = operand(base);
        std::string s = b;
        for (int k = 1; k < n.to_int(); ++k) s += " * " + b;
        return "(" + s + ")";
      }
      if (n.is_equal(GiNaC::numeric(1, 2))) return "std::sqrt(" + text(base, lines) + ")";
      if (n.is_integer() && n.is_negative()) return "1.0 / " + operand(GiNaC::pow(base, -expo));
      if (n.is_equal(GiNaC::numeric(-1, 2))) return "1.0 / std::sqrt(" + text(base, lines) + ")";
    }
    return "std::pow(" + text(base, lines) + ", " + text(expo, lines) + ")";
  }
  if (GiNaC::is_a<GiNaC::function>(e)) {
    std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::vector<std::string> args;
    for (std::size_t i = 0; i < e.nops(); ++i) args.push_back(text(e.op(i), lines));
    if (name == "sign") return "static_cast<double>((" + args[0] + " > 0.0) - (" + args[0] + " < 0.0))";
    if (name == "step") return "(" + args[0] + " > 0.0 ? 1.0 : (" + args[0] + " < 0.0 ? 0.0 : 0.5))";
    if (name == "min" || name == "max") return "std::f" + name + "(" + args[0] + ", " + args[1] + ")";
    std::string s = "std::" + name + "(";
    for (std::size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
    return s + ")";
  }
  if (GiNaC::is_a<GiNaC::constant>(e)) return double_literal(GiNaC::ex_to<GiNaC::numeric>(e.evalf()).to_double());
  std::ostringstream s;
  s << e;
  unbound_.push_back("unsupported expression " + s.str());
  return "0.0";
}

}  // namespace bondc::codegen
