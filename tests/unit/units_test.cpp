#include "support/units.h"

#include <gtest/gtest.h>

#include <climits>
#include <limits>

namespace bondc {
namespace {

Unit parse(const char* s) { return lookup_unit_symbol(s)->unit; }

TEST(Units, DerivedUnitsAreConsistent) {
  EXPECT_EQ(parse("N") * parse("m"), parse("J"));
  EXPECT_EQ(parse("J") / parse("s"), parse("W"));
  EXPECT_EQ(parse("V") * parse("A"), parse("W"));
  EXPECT_EQ(parse("V") / parse("A"), parse("Ohm"));
  EXPECT_EQ(parse("C") / parse("V"), parse("F"));
  EXPECT_EQ(parse("Wb") / parse("A"), parse("H"));
  EXPECT_EQ(parse("Pa") * parse("m").pow({3, 1}), parse("J"));
  EXPECT_TRUE(parse("rad").is_dimensionless());
}

// Exponents past Rational::kMax (and the lround of a huge double, which
// once reached std::gcd as LONG_MIN) give the invalid rational, which every
// operation keeps, instead of undefined behaviour.
TEST(Units, ExponentOverflowIsInvalidNotUndefined) {
  EXPECT_FALSE(Rational::twelfths(3e120).valid());
  EXPECT_FALSE(Rational::twelfths(-1e300).valid());
  EXPECT_FALSE(Rational::twelfths(std::numeric_limits<double>::quiet_NaN()).valid());
  EXPECT_FALSE(Rational::of(LONG_MIN, 12).valid());
  EXPECT_EQ(Rational::twelfths(1.5), (Rational{3, 2}));
  Rational big = Rational::of(Rational::kMax);
  EXPECT_TRUE(big.valid());
  EXPECT_FALSE(((big + Rational{1, 1}).valid()));
  EXPECT_FALSE((big * big).valid());
  EXPECT_FALSE(((Rational{0, 0} + Rational{1, 1}).valid()));
  EXPECT_FALSE(((Rational{1, 1} / Rational{0, 1}).valid()));
  EXPECT_FALSE((Rational{0, 0}.is_zero()));
  Unit m = parse("m");
  EXPECT_TRUE((m.pow({1000, 1}).valid()));
  EXPECT_FALSE((m.pow({1000, 1}).pow({1000, 1}).pow({1000, 1}).valid()));
  EXPECT_FALSE(((m.pow(big) * m).valid()));
  EXPECT_FALSE((m.pow(big).pow({2, 1}).is_dimensionless()));
  EXPECT_EQ((m.pow(big).pow({2, 1}).str()), "(exponent out of range)");
}

TEST(Units, PrefixesScale) {
  auto mm = lookup_unit_symbol("mm");
  ASSERT_TRUE(mm);
  EXPECT_DOUBLE_EQ(mm->scale, 1e-3);
  EXPECT_EQ(mm->unit, parse("m"));
  EXPECT_DOUBLE_EQ(lookup_unit_symbol("kN")->scale, 1e3);
  EXPECT_DOUBLE_EQ(lookup_unit_symbol("uF")->scale, 1e-6);
  EXPECT_FALSE(lookup_unit_symbol("kkg"));
  EXPECT_FALSE(lookup_unit_symbol("furlong"));
  EXPECT_DOUBLE_EQ(lookup_unit_symbol("min")->scale, 60.0);  // minutes, not milli-inches
}

TEST(Units, RationalPowers) {
  Unit v2 = parse("Ohm") * parse("W");
  EXPECT_EQ(v2.pow({1, 2}), parse("V"));
  EXPECT_EQ(parse("m").pow({1, 2}).pow({2, 1}), parse("m"));
}

TEST(Units, ReadableNames) {
  EXPECT_EQ(parse("N").str(), "N");
  EXPECT_EQ((parse("N") / parse("m")).str(), "kg/s^2");
  EXPECT_EQ((parse("N") * parse("m")).str(), "J");
  EXPECT_EQ(Unit{}.str(), "1");
  EXPECT_EQ((parse("m") / (parse("s") * parse("A"))).str(), "m/(s*A)");
  EXPECT_EQ(parse("m").pow({1, 2}).str(), "m^(1/2)");
}

}  // namespace
}  // namespace bondc
