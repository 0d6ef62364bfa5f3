#pragma once
/// @file
/// Sound enclosures of symbolic expressions: the part of the passivity
/// prover that shows an energy bounded below or a resistor's power e*f
/// non-negative.
///
/// bound(e, domain) evaluates e in interval arithmetic (passivity/interval.h)
/// with every symbol ranging over its interval in the domain, and adds
/// rules that plain interval arithmetic lacks:
///  - even powers, abs and sqrt are non-negative, exp positive, sin, cos,
///    tanh, atan, sign bounded;
///  - products of factors whose signs follow one common argument g, such as
///    f * tanh(f/c) (c > 0), e * sign(e) or x^3 * atan(2*x), are paired: a
///    pair's sign is known even though neither factor's is. A factor "follows"
///    g with polarity s when sign(factor) is 0 or s*sign(g) for every value:
///    g itself, odd powers of it, tanh, atan, asin and sign of it, each times
///    factors of known sign.
/// The result holds at every point of the domain where the expression is
/// defined; `defined` is false when it may not be (a divisor interval that
/// contains 0, the root or logarithm of a possibly negative value, a
/// function the prover does not know), and a claim needs it true.

#include <map>
#include <optional>

#include <ginac/ginac.h>

#include "passivity/interval.h"

namespace bondc::passivity {

/// The values each symbol may take. A symbol not in the domain may take
/// any real value. Parameters are constant in one system (a bound that
/// holds for each of their values is enough); every other symbol is a
/// signal, over whose values a bound must hold uniformly.
class Domain {
 public:
  void set(const GiNaC::ex& symbol, Interval range) { ranges_[symbol] = {range, false}; }
  void set_parameter(const GiNaC::ex& symbol, Interval range) { ranges_[symbol] = {range, true}; }
  Interval of(const GiNaC::ex& symbol) const;
  bool is_parameter(const GiNaC::ex& symbol) const;
  /// True when every symbol in `e` is a parameter.
  bool depends_on_parameters_only(const GiNaC::ex& e) const;

 private:
  struct Entry {
    Interval range;
    bool parameter;
  };
  std::map<GiNaC::ex, Entry, GiNaC::ex_is_less> ranges_;
};

struct Bound {
  Interval range = Interval::entire();
  bool defined = false;
};

/// Expansions with more terms than this are not attempted: (a+b+c+d)^40
/// would not finish. Hostile laws must not hang the verifier.
inline constexpr double kMaxExpandedTerms = 1e5;

/// e.expand(), or nullopt when a cheap upper estimate of the number of its
/// terms exceeds kMaxExpandedTerms.
std::optional<GiNaC::ex> expanded_if_small(const GiNaC::ex& e);

/// An enclosure of `e` over `domain`.
Bound bound(const GiNaC::ex& e, const Domain& domain);

/// The tighter of the enclosures of `e` and of its expanded form (both are
/// sound, so is their intersection; expanding separates x*(c*x + d*tanh(x))
/// into terms the pairing rule sees), or of `e` alone when its expansion
/// is too large. `defined` is that of `e` as written.
Bound best_bound(const GiNaC::ex& e, const Domain& domain);

/// True when e >= 0 at every point of the domain (and e is defined there).
bool proves_nonnegative(const GiNaC::ex& e, const Domain& domain);
/// True when e > 0 at every point of the domain.
bool proves_positive(const GiNaC::ex& e, const Domain& domain);

/// True when `e`, a polynomial in the single symbol `x` of even degree, has
/// coefficients that depend on parameters only and are defined over the
/// domain, and a leading coefficient shown positive: then e is bounded below
/// in x for each value of the parameters (x^4/4 - x^2/2, whose terms interval
/// arithmetic cannot bound together). Factors k >= 0 that depend on
/// parameters only are set aside first: k * P(x) >= k * inf P.
bool proves_even_polynomial_bounded_below(const GiNaC::ex& e, const GiNaC::ex& x, const Domain& domain);

}  // namespace bondc::passivity
