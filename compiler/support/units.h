#pragma once
/// @file
/// Physical units as exponent vectors over the SI base dimensions, with
/// rational exponents (so that sqrt of a unit is a unit, as a resistor law
/// e = r f needs when only r is known: e^2 = r W).

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace bondc {

/// A rational exponent p/q with q > 0, always reduced, and |p|, q at most
/// kMax. A result past that (an exponent no physical unit has, such as
/// f^(10^120)) is the invalid value {0, 0}, which every operation keeps:
/// callers report it where it arises (Unit::valid()).
struct Rational {
  static constexpr long kMax = 1L << 20;
  int num = 0;
  int den = 1;
  static Rational of(long n, long d = 1);
  /// The exponent nearest to x in twelfths (the unit checker's reading of a
  /// numeric exponent); invalid when x is not finite or out of range.
  static Rational twelfths(double x);
  bool valid() const { return den != 0; }
  bool operator==(const Rational&) const = default;
  Rational operator+(Rational o) const { return of(long(num) * o.den + long(o.num) * den, long(den) * o.den); }
  Rational operator-(Rational o) const { return of(long(num) * o.den - long(o.num) * den, long(den) * o.den); }
  Rational operator*(Rational o) const { return of(long(num) * o.num, long(den) * o.den); }
  Rational operator/(Rational o) const { return of(long(num) * o.den, long(den) * o.num); }
  Rational operator-() const { return of(-long(num), den); }
  bool is_zero() const { return num == 0 && den != 0; }
};

/// A unit of measure: kg^a m^b s^c A^d K^e mol^f cd^g. Radians are
/// dimensionless (SI), so N*m*rad/s is a watt.
class Unit {
 public:
  enum Base { kMetre, kKilogram, kSecond, kAmpere, kKelvin, kMole, kCandela, kBaseCount };

  Unit() = default;
  static Unit dimensionless() { return {}; }
  static Unit base(Base b, Rational power = {1, 1});

  Unit operator*(const Unit& o) const;
  Unit operator/(const Unit& o) const;
  Unit pow(Rational p) const;
  bool operator==(const Unit&) const = default;
  /// False when an exponent overflowed (Rational::valid()).
  bool valid() const;
  bool is_dimensionless() const;
  Rational exponent(Base b) const { return exp_[b]; }

  /// Readable form: a named SI unit where one matches exactly ("N", "Ohm"),
  /// otherwise base units ("kg*m^2/s^2" is shown as "J"; "kg/s" stays).
  std::string str() const;

  // Frequently used units.
  static Unit watt();
  static Unit joule();
  static Unit second();

 private:
  std::array<Rational, kBaseCount> exp_{};
};

/// A unit symbol with its factor to SI, e.g. "mm" = 1e-3 m, "deg" = pi/180.
struct ScaledUnit {
  double scale = 1.0;
  Unit unit;
};

/// Looks up a unit symbol with an optional SI prefix ("kN", "mm", "uF").
/// Returns nullopt for an unknown symbol.
std::optional<ScaledUnit> lookup_unit_symbol(std::string_view symbol);

}  // namespace bondc
