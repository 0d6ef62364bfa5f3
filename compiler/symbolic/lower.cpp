#include "symbolic/lower.h"

#include <cmath>

namespace bondc::symbolic {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

ex sign_eval(const ex& x) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(x)) {
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(x);
    if (n.is_real()) return n.is_zero() ? 0 : (n.is_positive() ? 1 : -1);
  }
  return sign(x).hold();
}
ex sign_evalf(const ex& x) { return sign_eval(x.evalf()); }
ex sign_deriv(const ex&, unsigned) { return 0; }

ex min_deriv(const ex& a, const ex& b, unsigned param) {
  // d min(a, b)/da = step(b - a); GiNaC's step(0) is 1/2, the average.
  return param == 0 ? GiNaC::step(b - a) : GiNaC::step(a - b);
}
ex max_deriv(const ex& a, const ex& b, unsigned param) {
  return param == 0 ? GiNaC::step(a - b) : GiNaC::step(b - a);
}
ex min_eval(const ex& a, const ex& b) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(a) && GiNaC::is_exactly_a<GiNaC::numeric>(b))
    return GiNaC::ex_to<GiNaC::numeric>(a) < GiNaC::ex_to<GiNaC::numeric>(b) ? a : b;
  return min(a, b).hold();
}
ex max_eval(const ex& a, const ex& b) {
  if (GiNaC::is_exactly_a<GiNaC::numeric>(a) && GiNaC::is_exactly_a<GiNaC::numeric>(b))
    return GiNaC::ex_to<GiNaC::numeric>(a) < GiNaC::ex_to<GiNaC::numeric>(b) ? b : a;
  return max(a, b).hold();
}

}  // namespace

REGISTER_FUNCTION(sign, eval_func(sign_eval).evalf_func(sign_evalf).derivative_func(sign_deriv))
REGISTER_FUNCTION(min, eval_func(min_eval).derivative_func(min_deriv))
REGISTER_FUNCTION(max, eval_func(max_eval).derivative_func(max_deriv))

namespace {

matrix scalar_matrix(const ex& e) {
  matrix m(1, 1);
  m(0, 0) = e;
  return m;
}

/// A literal as an exact rational when it is one with a short decimal or
/// binary expansion (2, 0.5, 1e-4), so that H = x^2/2 differentiates to x
/// rather than 1.0*x; other values stay floating point.
GiNaC::numeric exact(double v) {
  if (!std::isfinite(v)) return GiNaC::numeric(v);
  for (long den : {1L, 2L, 4L, 8L, 10L, 100L, 1000L, 10000L, 100000L, 1000000L}) {
    double scaled = v * double(den);
    if (std::abs(scaled) < 1e15 && scaled == std::round(scaled))
      return GiNaC::numeric(static_cast<long>(std::round(scaled)), den);
  }
  return GiNaC::numeric(v);
}

class Lowerer {
 public:
  explicit Lowerer(const LowerContext& cx) : cx_(cx) {}

  std::optional<matrix> run(const ir::Expr& e) {
    using K = ir::Expr::Kind;
    const Symbols& s = *cx_.symbols;
    switch (e.kind) {
      case K::kNumber: return scalar_matrix(exact(e.number));
      case K::kParam: return scalar_matrix(s.param(e.index));
      case K::kInput: return scalar_matrix(s.input(e.index));
      case K::kTime: return scalar_matrix(s.time());
      case K::kState: return state(e.index);
      case K::kEffort:
      case K::kFlow:
        if (!cx_.port) return fail(e, "a port variable is only meaningful in a resistor law");
        return cx_.port(e.index, e.kind == K::kEffort);
      case K::kUnary: {
        auto a = run(e.args[0]);
        if (!a) return a;
        return e.op == '-' ? a->mul_scalar(-1) : *a;
      }
      case K::kBinary: return binary(e);
      case K::kCall: return call(e);
      case K::kIndex: return index(e);
      case K::kList: return list(e);
    }
    return fail(e, "unsupported expression");
  }

  Lowered result(std::optional<matrix> m) {
    Lowered out;
    out.value = std::move(m);
    out.error = error_;
    out.where = where_;
    return out;
  }

 private:
  std::optional<matrix> fail(const ir::Expr& e, std::string message) {
    if (error_.empty()) {
      error_ = std::move(message);
      where_ = e.range;
    }
    return std::nullopt;
  }

  matrix state(int element) const {
    const Symbols& s = *cx_.symbols;
    int first = s.state_offset(element);
    int n = 0;
    while (first + n < s.state_count() && s.state_element(first + n) == element) ++n;
    matrix m(static_cast<unsigned>(n), 1);
    for (int k = 0; k < n; ++k) m(unsigned(k), 0) = s.state(element, k);
    return m;
  }

  std::optional<matrix> binary(const ir::Expr& e) {
    auto a = run(e.args[0]);
    auto b = run(e.args[1]);
    if (!a || !b) return std::nullopt;
    switch (e.op) {
      case '+':
      case '-': {
        if (is_scalar(*a) && is_scalar(*b))
          return scalar_matrix(e.op == '+' ? scalar(*a) + scalar(*b) : scalar(*a) - scalar(*b));
        if (a->rows() != b->rows() || a->cols() != b->cols())
          return fail(e, "operands of '" + std::string(1, e.op) + "' have shapes " + shape(*a) + " and " + shape(*b));
        return e.op == '+' ? a->add(*b) : a->sub(*b);
      }
      case '*':
        if (is_scalar(*a)) return b->mul_scalar(scalar(*a));
        if (is_scalar(*b)) return a->mul_scalar(scalar(*b));
        if (a->cols() != b->rows())
          return fail(e, "cannot multiply a " + shape(*a) + " matrix by a " + shape(*b) + " one");
        return a->mul(*b);
      case '/':
        if (!is_scalar(*b)) return fail(e, "the divisor must be a scalar, not " + shape(*b));
        return a->mul_scalar(1 / scalar(*b));
      case '^':
        if (!is_scalar(*a) || !is_scalar(*b)) return fail(e, "'^' takes scalars");
        return scalar_matrix(GiNaC::pow(scalar(*a), scalar(*b)));
      default: break;
    }
    return fail(e, "unknown operator");
  }

  std::optional<matrix> call(const ir::Expr& e) {
    std::vector<matrix> args;
    for (const ir::Expr& a : e.args) {
      auto v = run(a);
      if (!v) return std::nullopt;
      args.push_back(std::move(*v));
    }
    const std::string f(e.function);
    if (f == "dot") {
      if (args[0].cols() != 1 || args[1].cols() != 1 || args[0].rows() != args[1].rows())
        return fail(e, "dot takes two vectors of equal length, given " + shape(args[0]) + " and " + shape(args[1]));
      GiNaC::exvector terms;
      for (unsigned r = 0; r < args[0].rows(); ++r) terms.push_back(args[0](r, 0) * args[1](r, 0));
      return scalar_matrix(sum(terms));
    }
    if (f == "norm" || f == "sum") {
      GiNaC::exvector terms;
      for (unsigned r = 0; r < args[0].rows(); ++r)
        for (unsigned c = 0; c < args[0].cols(); ++c)
          terms.push_back(f == "norm" ? GiNaC::pow(args[0](r, c), 2) : args[0](r, c));
      return scalar_matrix(f == "norm" ? GiNaC::sqrt(sum(terms)) : sum(terms));
    }
    for (const matrix& a : args)
      if (!is_scalar(a)) return fail(e, "'" + f + "' takes scalars, given a " + shape(a) + " value");
    ex x = scalar(args[0]);
    if (args.size() == 2) {
      ex y = scalar(args[1]);
      if (f == "atan2") return scalar_matrix(GiNaC::atan2(x, y));
      if (f == "min") return scalar_matrix(min(x, y));
      if (f == "max") return scalar_matrix(max(x, y));
    }
    static const std::vector<std::pair<const char*, ex (*)(const ex&)>> kUnary = {
        {"sin", [](const ex& v) -> ex { return GiNaC::sin(v); }},
        {"cos", [](const ex& v) -> ex { return GiNaC::cos(v); }},
        {"tan", [](const ex& v) -> ex { return GiNaC::tan(v); }},
        {"asin", [](const ex& v) -> ex { return GiNaC::asin(v); }},
        {"acos", [](const ex& v) -> ex { return GiNaC::acos(v); }},
        {"atan", [](const ex& v) -> ex { return GiNaC::atan(v); }},
        {"exp", [](const ex& v) -> ex { return GiNaC::exp(v); }},
        {"log", [](const ex& v) -> ex { return GiNaC::log(v); }},
        {"sqrt", [](const ex& v) -> ex { return GiNaC::sqrt(v); }},
        {"abs", [](const ex& v) -> ex { return GiNaC::abs(v); }},
        {"sign", [](const ex& v) -> ex { return sign(v); }},
        {"tanh", [](const ex& v) -> ex { return GiNaC::tanh(v); }},
    };
    for (const auto& [name, fn] : kUnary)
      if (f == name) return scalar_matrix(fn(x));
    return fail(e, "unknown function '" + f + "'");
  }

  std::optional<matrix> index(const ir::Expr& e) {
    auto v = run(e.args[0]);
    auto i = run(e.args[1]);
    if (!v || !i) return std::nullopt;
    ex k = scalar(*i).evalf();
    if (!is_scalar(*i) || !GiNaC::is_a<GiNaC::numeric>(k))
      return fail(e.args[1], "an index must be a constant");
    double kd = GiNaC::ex_to<GiNaC::numeric>(k).to_double();
    long row = std::lround(kd);
    if (std::abs(kd - double(row)) > 0 || row < 0 || row >= long(v->rows()))
      return fail(e.args[1], "index " + std::to_string(kd) + " is outside 0.." + std::to_string(int(v->rows()) - 1));
    matrix out(1, v->cols());
    for (unsigned c = 0; c < v->cols(); ++c) out(0, c) = (*v)(unsigned(row), c);
    return v->cols() == 1 ? scalar_matrix(out(0, 0)) : out;
  }

  std::optional<matrix> list(const ir::Expr& e) {
    std::vector<matrix> items;
    for (const ir::Expr& a : e.args) {
      auto v = run(a);
      if (!v) return std::nullopt;
      items.push_back(std::move(*v));
    }
    if (items.empty()) return fail(e, "an empty list has no value");
    // [a, b, c]: a column vector; [[a, b], [c, d]]: rows of a matrix.
    unsigned width = items[0].rows() * items[0].cols();
    bool rows = !is_scalar(items[0]);
    matrix out(static_cast<unsigned>(items.size()), rows ? width : 1);
    for (unsigned r = 0; r < items.size(); ++r) {
      const matrix& it = items[r];
      if ((rows && (it.cols() != 1 || it.rows() != width)) || (!rows && !is_scalar(it)))
        return fail(e.args[r], "list items must all be scalars or all be rows of equal length");
      for (unsigned c = 0; c < (rows ? width : 1); ++c) out(r, c) = it(c, 0);
    }
    return out;
  }

  static std::string shape(const matrix& m) { return std::to_string(m.rows()) + "x" + std::to_string(m.cols()); }

  const LowerContext& cx_;
  std::string error_;
  SourceRange where_;
};

}  // namespace

Lowered lower(const ir::Expr& expr, const LowerContext& cx) {
  Lowerer l(cx);
  try {
    auto m = l.run(expr);
    return l.result(std::move(m));
  } catch (const std::exception& e) {
    // GiNaC throws on what has no value: log(0), 1/0, a pole of tan.
    Lowered out;
    out.error = std::string("this law has no value: ") + e.what();
    out.where = expr.range;
    return out;
  }
}

}  // namespace bondc::symbolic
