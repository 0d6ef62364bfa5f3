#include <gtest/gtest.h>

#include "test_support.h"

namespace bondc {
namespace {

using testing::codes;
using testing::compile;
using V = std::vector<std::string>;

Unit u(const char* s) { return lookup_unit_symbol(s)->unit; }

TEST(UnitCheck, InfersBondUnitsFromStorageAndSources) {
  auto c = compile(R"(model MSD {
    param m: kg = 1; param k: N/m = 1; param b: N*s/m = 1;
    input F: N;
    Se force { e = F; }
    I mass { state p: N*s; H = p^2 / (2*m); }
    C spring { state x: m; H = 0.5 * k * x^2; }
    R damper { e = b * f; }
    1 v;
    bond force -> v; bond v -> mass; bond v -> spring; bond v -> damper;
  })", Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  for (const ir::Bond& b : c->graph->bonds) {
    ASSERT_TRUE(b.effort_unit);
    EXPECT_EQ(*b.effort_unit, u("N"));
    EXPECT_EQ(*b.flow_unit, u("m") / u("s"));
  }
}

TEST(UnitCheck, ResistorLawAloneFixesTheUnits) {
  // Nothing but R: e = r f with r in Ohm gives E^2 = Ohm*W, so E = V.
  auto c = compile(R"(model M {
    param r: Ohm = 10;
    R a { e = r * f; }
    port p;
    bond p -> a;
  })", Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(*c->graph->bonds[0].effort_unit, u("V"));
  EXPECT_EQ(*c->graph->bonds[0].flow_unit, u("A"));
}

TEST(UnitCheck, NumbersAreDimensionless) {
  auto c = compile(R"(model M {
    param m: kg = 1;
    Se g { e = m * 9.81; }
    I mass { state p: N*s; H = p^2 / (2*m); }
    1 v; bond g -> v; bond v -> mass;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_NE(c->diags.diagnostics()[0].message.find("'kg'"), std::string::npos);
}

TEST(UnitCheck, EnergyMustBeJoules) {
  auto c = compile(R"(model M {
    param k: N/m = 1;
    C s { state x: m; H = k * x; }
    0 j; bond j -> s;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
}

TEST(UnitCheck, EnergyMustBeScalar) {
  auto c = compile(R"(model M {
    param k: N/m = 1;
    C s[2] { state x: m; H = 0.5 * k * x^2; }
    0 j; bond j -> s;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"shape-mismatch"}));
}

TEST(UnitCheck, ResistorLawMustMatchTheBond) {
  auto c = compile(R"(model M {
    param k: N/m = 1; param b: N*s = 1;
    C s { state x: m; H = 0.5 * k * x^2; }
    R r { e = b * f; }
    1 v; bond v -> s; bond v -> r;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
}

TEST(UnitCheck, NonlinearValveLaw) {
  auto c = compile(R"(model M {
    param A: m^2 = 1; param rho: kg/m^3 = 1000; param g: m/s^2 = 9.81;
    param cd: m^3/s/Pa = 1;
    C tank { state V: m^3; H = rho * g * V^2 / (2 * A); }
    R valve { f = cd * sign(e) * sqrt(abs(e)); }
    0 p; bond p -> tank; bond p -> valve;
  })", Stage::kUnits);
  // cd * sqrt(Pa) must be m^3/s: cd has m^3/(s*Pa), so the law is off by Pa^(1/2).
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
}

TEST(UnitCheck, TransformersAndGyratorsRelateTheirPorts) {
  auto c = compile(testing::kDcMotor, Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(*c->graph->bonds[3].effort_unit, u("N") * u("m"));
}

TEST(UnitCheck, TransformerModulusMustFit) {
  auto c = compile(R"(model M {
    param n: m = 2;
    input F: N;
    Se a { e = F; }
    Se b { e = F; }
    TF t { r = n; }
    bond a -> t -> b;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
}

TEST(UnitCheck, JunctionsShareUnits) {
  auto c = compile(R"(model M {
    input F: N; input u: V;
    Se a { e = F; }
    Se b { e = u; }
    1 j; bond a -> j; bond j -> b;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
}

TEST(UnitCheck, TranscendentalArgumentsAreDimensionless) {
  auto c = compile(R"(model M {
    param k: N/m = 1;
    C s { state x: m; H = k * sin(x); }
    0 j; bond j -> s;
  })", Stage::kUnits);
  EXPECT_EQ(codes(*c), (V{"unit-mismatch"}));
}

}  // namespace
}  // namespace bondc

namespace bondc {
namespace {

TEST(UnitCheck, ResistorLawUsesTheKnownBondUnit) {
  // Smooth Coulomb friction: f appears inside tanh, so the law can only be
  // checked with the bond's flow unit (m/s) substituted.
  auto c = testing::compile(R"(model Friction {
    param m: kg = 1; param Fc: N = 2; param v0: m/s = 0.01; param b: N*s/m = 0.1;
    I x { state p: N*s; H = p^2 / (2*m); }
    R fr { e = Fc * tanh(f / v0) + b * f; }
    1 v; bond v -> x; bond v -> fr;
  })", Stage::kUnits);
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
}

}  // namespace
}  // namespace bondc
