#include "passivity/bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace bondc::passivity {

Interval Domain::of(const GiNaC::ex& symbol) const {
  auto it = ranges_.find(symbol);
  return it == ranges_.end() ? Interval::entire() : it->second.range;
}

bool Domain::is_parameter(const GiNaC::ex& symbol) const {
  auto it = ranges_.find(symbol);
  return it != ranges_.end() && it->second.parameter;
}

bool Domain::depends_on_parameters_only(const GiNaC::ex& e) const {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it) && !is_parameter(*it)) return false;
  return true;
}

namespace {

using GiNaC::ex;

constexpr double kInf = std::numeric_limits<double>::infinity();

Bound undefined(Interval where_defined = Interval::entire()) { return {where_defined, false}; }
Bound defined(Interval range, bool is_defined = true) { return {range, is_defined}; }

// `e` follows `g` with `polarity` s: sign(e) is 0 or s * sign(g) wherever
// e is defined.
struct Follows {
  ex g;
  int polarity;
};

class Prover {
 public:
  explicit Prover(const Domain& domain) : domain_(domain) {}

  Bound bound(const ex& e) {
    auto it = cache_.find(e);
    if (it != cache_.end()) return it->second;
    Bound b = compute(e);
    cache_.emplace(e, b);
    return b;
  }

 private:
  Bound compute(const ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e)) return number(GiNaC::ex_to<GiNaC::numeric>(e));
    if (GiNaC::is_a<GiNaC::symbol>(e)) return defined(domain_.of(e));
    if (GiNaC::is_a<GiNaC::constant>(e)) {
      if (e.is_equal(GiNaC::Pi)) return defined({std::numbers::pi, std::nextafter(std::numbers::pi, kInf)});
      return undefined();
    }
    if (GiNaC::is_a<GiNaC::add>(e)) {
      Bound sum = defined(Interval::point(0));
      for (const ex& term : e) {
        Bound b = bound(term);
        sum = defined(sum.range + b.range, sum.defined && b.defined);
      }
      return sum;
    }
    if (GiNaC::is_a<GiNaC::mul>(e)) return product(e);
    if (GiNaC::is_a<GiNaC::power>(e)) return power(e.op(0), e.op(1));
    if (GiNaC::is_a<GiNaC::function>(e)) return function(e);
    return undefined();
  }

  static Bound number(const GiNaC::numeric& n) {
    if (!n.is_real()) return undefined();
    if (n.is_rational()) {
      // Integers up to 2^53 are doubles; their quotient rounds outward.
      const GiNaC::numeric exact_limit(9007199254740992L);
      GiNaC::numeric num = n.numer(), den = n.denom();
      if (GiNaC::abs(num) <= exact_limit && den <= exact_limit) {
        Interval v = Interval::point(num.to_double());
        return defined(den.is_equal(1) ? v : v * reciprocal(Interval::point(den.to_double())));
      }
    }
    return defined(Interval::around(n.to_double()));
  }

  // 1/d where d ranges over `b`.
  static Bound inverse(const Bound& b) {
    const Interval& d = b.range;
    if (d.lo > 0 || d.hi < 0) return defined(reciprocal(d), b.defined);
    if (d.lo == 0 && d.hi > 0) return undefined(reciprocal({d.hi, kInf}));
    if (d.hi == 0 && d.lo < 0) return undefined(reciprocal({-kInf, d.lo}));
    return undefined();
  }

  Bound power(const ex& base, const ex& exponent) {
    if (!GiNaC::is_a<GiNaC::numeric>(exponent)) return undefined();
    const GiNaC::numeric& p = GiNaC::ex_to<GiNaC::numeric>(exponent);
    Bound b = bound(base);
    if (p.is_integer()) {
      if (GiNaC::abs(p) > 1024) return undefined();
      long n = p.to_long();
      Bound r = defined(passivity::power(b.range, n < 0 ? -n : n), b.defined);
      return n < 0 ? inverse(r) : r;
    }
    if (!p.is_real()) return undefined();
    Interval pi = number(p).range;
    if (p.is_equal(GiNaC::numeric(1, 2))) {
      // sqrt: defined for a non-negative radicand only.
      if (b.range.hi < 0) return undefined();
      return defined(passivity::sqrt(b.range), b.defined && b.range.lo >= 0);
    }
    if (p.is_positive()) {
      if (b.range.hi < 0) return undefined();
      return defined(real_power(b.range, pi), b.defined && b.range.lo >= 0);
    }
    if (b.range.hi <= 0) return undefined();
    return defined(real_power({std::max(b.range.lo, 0.0), b.range.hi}, pi), b.defined && b.range.lo > 0);
  }

  Bound function(const ex& e) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    std::vector<Bound> args;
    bool all_defined = true;
    for (const ex& a : e) {
      args.push_back(bound(a));
      all_defined = all_defined && args.back().defined;
    }
    const double pi_up = std::nextafter(std::numbers::pi, kInf);
    const double half_pi_up = std::nextafter(std::numbers::pi / 2, kInf);
    if (args.size() == 1) {
      const Interval& a = args[0].range;
      if (name == "sin" || name == "cos") return defined({-1, 1}, all_defined);
      if (name == "exp") return defined(passivity::exp(a), all_defined);
      if (name == "abs") return defined(passivity::abs(a), all_defined);
      if (name == "tanh") return defined(passivity::tanh(a), all_defined);
      if (name == "atan") return defined(passivity::atan(a), all_defined);
      if (name == "sign") return defined(passivity::sign(a), all_defined);
      if (name == "step") return defined({0, 1}, all_defined);
      if (name == "log") {
        if (a.lo > 0) return defined(passivity::log(a), all_defined);
        if (a.hi > 0) return undefined({-kInf, passivity::log({a.hi, a.hi}).hi});
        return undefined();
      }
      bool in_unit = a.lo >= -1 && a.hi <= 1;
      if (name == "asin") return defined({-half_pi_up, half_pi_up}, all_defined && in_unit);
      if (name == "acos") return defined({0, pi_up}, all_defined && in_unit);
    }
    if (args.size() == 2) {
      if (name == "min") return defined(passivity::min(args[0].range, args[1].range), all_defined);
      if (name == "max") return defined(passivity::max(args[0].range, args[1].range), all_defined);
      if (name == "atan2") return defined({-pi_up, pi_up}, all_defined);
    }
    return undefined();  // tan (poles) and anything unknown
  }

  // +1 or -1 when the values of `e` have one sign (0 counts as either), 0
  // when they may have both.
  int known_sign(const ex& e) {
    Interval r = bound(e).range;
    return r.lo >= 0 ? 1 : r.hi <= 0 ? -1 : 0;
  }

  Follows follows(const ex& e) {
    if (GiNaC::is_a<GiNaC::mul>(e)) {
      std::optional<ex> open;
      int polarity = 1;
      for (const ex& factor : e) {
        int s = known_sign(factor);
        if (s != 0) {
          polarity *= s;
        } else if (open) {
          return {e, 1};  // two factors of unknown sign
        } else {
          open = factor;
        }
      }
      if (!open) return {e, 1};
      Follows f = follows(*open);
      return {f.g, f.polarity * polarity};
    }
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1))) {
      const GiNaC::numeric& p = GiNaC::ex_to<GiNaC::numeric>(e.op(1));
      if (p.is_integer() && p.is_positive() && p.is_odd()) return follows(e.op(0));
    }
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      // Odd and increasing, zero at zero: the sign of the argument.
      if (name == "tanh" || name == "atan" || name == "asin" || name == "sign") return follows(e.op(0));
    }
    return {e, 1};
  }

  Bound product(const ex& e) {
    // Factors of unknown sign are grouped by the argument their sign follows
    // and paired within a group: sign(f1 f2) is 0 or s1 s2, and |f1 f2| is at
    // most the product of their magnitudes.
    std::vector<Bound> pieces;
    std::map<ex, std::vector<std::pair<Bound, int>>, GiNaC::ex_is_less> groups;
    for (const ex& factor : e) {
      Bound b = bound(factor);
      if (known_sign(factor) != 0) {
        pieces.push_back(b);
        continue;
      }
      Follows f = follows(factor);
      groups[f.g].emplace_back(b, f.polarity);
    }
    for (const auto& [g, members] : groups) {
      std::size_t k = 0;
      for (; k + 1 < members.size(); k += 2) {
        const auto& [b1, s1] = members[k];
        const auto& [b2, s2] = members[k + 1];
        Interval size = Interval{0, b1.range.magnitude()} * Interval{0, b2.range.magnitude()};
        pieces.push_back(defined(s1 * s2 > 0 ? size : -size, b1.defined && b2.defined));
      }
      if (k < members.size()) pieces.push_back(members[k].first);
    }
    Bound result = defined(Interval::point(1));
    for (const Bound& b : pieces) result = defined(result.range * b.range, result.defined && b.defined);
    return result;
  }

  const Domain& domain_;
  std::map<ex, Bound, GiNaC::ex_is_less> cache_;
};

// An upper estimate of the number of terms of e.expand(): sums add,
// products multiply, positive integer powers raise; a function argument
// expands on its own and counts as one term outside.
double expanded_terms(const ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
    bool sum = GiNaC::is_a<GiNaC::add>(e);
    double n = sum ? 0 : 1;
    for (const ex& op : e) n = sum ? n + expanded_terms(op) : n * expanded_terms(op);
    return n;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
      GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer())
    return std::pow(expanded_terms(e.op(0)), GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
  double inner = 1;
  for (const ex& op : e) inner = std::max(inner, expanded_terms(op));
  return inner > kMaxExpandedTerms ? inner : 1;
}

}  // namespace

std::optional<GiNaC::ex> expanded_if_small(const GiNaC::ex& e) {
  if (expanded_terms(e) > kMaxExpandedTerms) return std::nullopt;
  return e.expand();
}

Bound bound(const GiNaC::ex& e, const Domain& domain) { return Prover(domain).bound(e); }

Bound best_bound(const GiNaC::ex& e, const Domain& domain) {
  Prover prover(domain);
  Bound as_written = prover.bound(e);
  auto expanded = expanded_if_small(e);
  if (!expanded) return as_written;
  return {as_written.range.meet(prover.bound(*expanded).range), as_written.defined};
}

bool proves_nonnegative(const GiNaC::ex& e, const Domain& domain) {
  Bound b = best_bound(e, domain);
  return b.defined && b.range.lo >= 0;
}

bool proves_positive(const GiNaC::ex& e, const Domain& domain) {
  Bound b = best_bound(e, domain);
  return b.defined && b.range.lo > 0;
}

bool proves_even_polynomial_bounded_below(const GiNaC::ex& e, const GiNaC::ex& x, const Domain& domain) {
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    ex rest = 1;
    bool set_aside = false;
    for (const ex& factor : e) {
      if (!factor.has(x) && domain.depends_on_parameters_only(factor) && proves_nonnegative(factor, domain)) {
        set_aside = true;
        continue;
      }
      rest *= factor;
    }
    if (set_aside) return proves_even_polynomial_bounded_below(rest, x, domain);
  }
  auto expanded = expanded_if_small(e);
  if (!expanded) return false;
  const ex& p = *expanded;
  if (!p.is_polynomial(x)) return false;
  int degree = p.degree(x);
  if (degree < 2 || degree % 2 != 0) return false;
  for (int k = 0; k <= degree; ++k) {
    ex c = p.coeff(x, k);
    if (!domain.depends_on_parameters_only(c) || !bound(c, domain).defined) return false;
  }
  return proves_positive(p.coeff(x, degree), domain);
}

}  // namespace bondc::passivity
