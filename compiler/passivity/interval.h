#pragma once
/// @file
/// Closed intervals of extended reals with outward rounding: the arithmetic
/// under the passivity prover (docs/design.md, "Passivity verification").
///
/// An Interval [lo, hi] stands for the real numbers x with lo <= x <= hi; an
/// infinite end means the set is unbounded on that side (infinity itself is
/// never a value). Every operation returns an interval that contains the
/// exact result for all operands in the operand intervals: the basic
/// operations (+, -, *, /, sqrt) round outward only when the rounded result
/// is inexact (decided by error-free transformations, so 0 * x stays exactly
/// 0 and x^2 of [0, 1] starts exactly at 0); the library functions (exp,
/// log, tanh, atan) are widened by kLibmUlps units in the last place, above
/// glibc's documented maximum errors for them.

namespace bondc::passivity {

struct Interval {
  double lo;
  double hi;

  static Interval entire();
  static Interval point(double v) { return {v, v}; }
  /// An interval around an exact value known only as `approx`, a conversion
  /// within one ulp (GiNaC's to_double of a rational or long float): two
  /// ulps either side, so that a power of two in between is no trap.
  static Interval around(double approx);

  bool contains_zero() const { return lo <= 0 && hi >= 0; }
  /// Largest absolute value, rounded up.
  double magnitude() const;
  /// The set of points in both (the caller knows they intersect).
  Interval meet(const Interval& o) const;
};

/// How many ulps the results of exp, log, tanh and atan are widened by.
inline constexpr int kLibmUlps = 4;

Interval operator+(const Interval& a, const Interval& b);
Interval operator-(const Interval& a);
Interval operator-(const Interval& a, const Interval& b);
Interval operator*(const Interval& a, const Interval& b);
/// 1/a; `a` must not contain 0 (the caller decides what an undefined
/// quotient means).
Interval reciprocal(const Interval& a);
/// a^n for an integer n >= 0.
Interval power(const Interval& a, long n);
/// sqrt(a) for a >= 0 (lo is clamped to 0 by the caller's check).
Interval sqrt(const Interval& a);
/// a^p for a non-integer exponent known to lie in `p` (an interval of one
/// sign): a >= 0 when p > 0, a > 0 when p < 0.
Interval real_power(const Interval& a, const Interval& p);
Interval abs(const Interval& a);
Interval exp(const Interval& a);
/// log(a) for a > 0.
Interval log(const Interval& a);
Interval tanh(const Interval& a);
Interval atan(const Interval& a);
Interval sign(const Interval& a);
Interval min(const Interval& a, const Interval& b);
Interval max(const Interval& a, const Interval& b);

}  // namespace bondc::passivity
