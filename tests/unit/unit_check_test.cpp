#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "analysis/causality.h"
#include "analysis/unit_check.h"
#include "emit/causality_report.h"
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
    TF tf { r = n; }
    bond a -> tf -> b;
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

// Component-wise units: multibonds that mix units, as twists and wrenches
// do. The language has no element that fixes mixed units yet (robots will),
// so these tests elaborate a model, pin units on some elements in the IR
// (Element::port_effort_units) and run the unit checker on it.
namespace bondc {
namespace {

Unit unit(const char* s) { return lookup_unit_symbol(s)->unit; }
const Unit kN = unit("N");
const Unit kNm = unit("N") * unit("m");
const std::vector<Unit> kWrench{kN, kN, kN, kNm, kNm, kNm};

// Elaborates `text`, lets `patch` edit the IR, then checks units.
template <class Patch>
std::unique_ptr<Compilation> check_patched(const std::string& text, Patch patch) {
  auto c = testing::compile(text, Stage::kElaborate);
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
  if (!c->graph) return c;
  patch(*c->graph);
  check_units(*c->graph, c->diags);
  return c;
}

void pin(ir::Graph& g, const std::string& element, std::vector<std::vector<Unit>> units) {
  int e = testing::element(g, element);
  ASSERT_GE(e, 0) << element;
  g.elements[static_cast<std::size_t>(e)].port_effort_units = std::move(units);
}

const ir::Bond& bond(const ir::Graph& g, const std::string& name) {
  for (const ir::Bond& b : g.bonds)
    if (b.name == name) return b;
  ADD_FAILURE() << "no bond " << name;
  return g.bonds.front();
}

std::string messages(const Compilation& c) {
  std::string out;
  for (const Diagnostic& d : c.diags.diagnostics()) out += d.message + "\n";
  return out;
}

// A frame's wrench through a 1- and a 0-junction to a wall, beside a scalar
// mass and a uniform 6-D push: each bond gets the units of its components.
constexpr const char* kWrenchChain = R"(model M {
  param m: kg = 1;
  input F: N;
  Sf frame[6] { f = 0; }
  1 v[6];
  0 n[6];
  Se wall[6] { e = 0; }
  Sf load[6] { f = 0; }
  bond b_frame: frame -> v; bond b_vn: v -> n; bond b_wall: n -> wall; bond b_load: n -> load;
  Se push[6] { e = [F, F, F, F, F, F]; }
  I body[6] { state p: N*s; H = dot(p, p) / (2*m); }
  1 w[6];
  bond b_push: push -> w; bond b_body: w -> body;
  Se src { e = F; }
  I mass { state p: N*s; H = p^2 / (2*m); }
  1 j;
  bond b_src: src -> j; bond b_mass: j -> mass;
})";

TEST(UnitCheckComponents, MixedUnitsPropagateThroughJunctions) {
  auto c = check_patched(kWrenchChain, [](ir::Graph& g) {
    pin(g, "frame", {kWrench});
    pin(g, "load", {kWrench});  // a second element fixing the same units agrees
  });
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  for (const char* name : {"b_frame", "b_vn", "b_wall", "b_load"}) {
    const ir::Bond& b = bond(g, name);
    EXPECT_EQ(b.effort_units, kWrench) << name;
    EXPECT_FALSE(b.effort_unit) << name << ": mixed bonds have no single effort unit";
    EXPECT_FALSE(b.flow_unit) << name;
  }
  for (const char* name : {"b_push", "b_body"}) {
    const ir::Bond& b = bond(g, name);
    EXPECT_EQ(b.effort_units, std::vector<Unit>(6, kN)) << name;
    ASSERT_TRUE(b.effort_unit) << name;
    EXPECT_EQ(*b.effort_unit, kN);
    EXPECT_EQ(*b.flow_unit, unit("m") / unit("s"));
  }
  EXPECT_EQ(bond(g, "b_mass").effort_units, std::vector<Unit>{kN});
  EXPECT_EQ(*bond(g, "b_mass").effort_unit, kN);
}

TEST(UnitCheckComponents, UnknownComponentsLeaveEffortUnitsEmpty) {
  // Nothing fixes the wrench chain: no units, neither per component nor as one.
  auto c = check_patched(kWrenchChain, [](ir::Graph&) {});
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_TRUE(bond(*c->graph, "b_vn").effort_units.empty());
  EXPECT_FALSE(bond(*c->graph, "b_vn").effort_unit);
  EXPECT_EQ(bond(*c->graph, "b_body").effort_units.size(), 6u);
}

TEST(UnitCheckComponents, ConflictBetweenPinsNamesTheComponent) {
  auto c = check_patched(kWrenchChain, [](ir::Graph& g) {
    pin(g, "frame", {kWrench});
    pin(g, "load", {{kN, kN, kN, kN, kNm, kNm}});
  });
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  const Diagnostic& d = c->diags.diagnostics()[0];
  EXPECT_EQ(d.message,
            "'load' needs effort unit 'N' on component 3 of bond 'b_load' (the unit it fixes on its port), "
            "but it is '" + kNm.str() + "'");
  ASSERT_FALSE(d.notes.empty());
  EXPECT_EQ(d.notes[0].message, "'frame' fixes it");
  // Pinned units are not the element's law: the error points at its name.
  EXPECT_NE(testing::rendered(*c).find("test.bg:8:6: error: 'load' needs"), std::string::npos)
      << testing::rendered(*c);
}

TEST(UnitCheckComponents, UniformLawOnAMixedBondNamesTheComponent) {
  auto c = check_patched(R"(model M {
    param m: kg = 1;
    Sf frame[6] { f = 0; }
    I body[6] { state p: N*s; H = dot(p, p) / (2*m); }
    1 v[6];
    bond b: frame -> v; bond v -> body;
  })", [](ir::Graph& g) { pin(g, "frame", {kWrench}); });
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_EQ(c->diags.diagnostics()[0].message,
            "'body' needs effort unit 'N' on component 3 of bond 'b1' (dp/dt), but it is '" + kNm.str() + "'");
}

TEST(UnitCheckComponents, ConflictAcrossAJunctionAndATransformerNamesTheComponent) {
  // The units elements fix come before the two-ports' moduli, so the
  // transformer reports the conflict, at the component where it arises.
  auto c = check_patched(R"(model M {
    Sf a[6] { f = 0; }
    TF tf[6] { r = 1; }
    Se z[6] { e = 0; }
    1 v[6];
    bond a -> v; bond ba: v -> tf; bond tf -> z;
  })", [](ir::Graph& g) {
    pin(g, "a", {kWrench});
    pin(g, "z", {{kN, kN, kN, kNm, kNm, kN}});  // t scales by 1: component 5 disagrees
  });
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_NE(messages(*c).find("the modulus of 'tf' (unit '1') contradicts the units of component 5 of"),
            std::string::npos)
      << messages(*c);
}

// A scalar TF (r in m) between a pinned wrench and a source of zero.
constexpr const char* kArm = R"(model M {
  param l: m = 0.5;
  Sf frame[6] { f = 0; }
  TF arm[6] { r = l; }
  Se env[6] { e = 0; }
  bond b1: env -> arm; bond b2: arm -> frame;
})";

TEST(UnitCheckComponents, ScalarTransformerScalesEachComponent) {
  auto c = check_patched(kArm, [](ir::Graph& g) { pin(g, "frame", {kWrench}); });
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  // e1 = r e2: E1 = m * E2, component by component.
  const Unit kNm2 = kNm * unit("m");
  EXPECT_EQ(bond(*c->graph, "b1").effort_units, (std::vector<Unit>{kNm, kNm, kNm, kNm2, kNm2, kNm2}));
  EXPECT_EQ(bond(*c->graph, "b2").effort_units, kWrench);
}

TEST(UnitCheckComponents, ScalarGyratorInvertsEachComponent) {
  auto c = check_patched(R"(model M {
    param k: m = 0.5;
    Sf frame[6] { f = 0; }
    GY g[6] { r = k; }
    Se env[6] { e = 0; }
    bond b1: env -> g; bond b2: g -> frame;
  })", [](ir::Graph& g) { pin(g, "frame", {kWrench}); });
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  // e1 = r f2: E1 = [r] W / E2, component by component.
  std::vector<Unit> want;
  for (const Unit& e2 : kWrench) want.push_back(unit("m") * Unit::watt() / e2);
  EXPECT_EQ(bond(*c->graph, "b1").effort_units, want);
}

TEST(UnitCheckComponents, ScalarTransformerConflictNamesTheComponent) {
  auto c = check_patched(kArm, [](ir::Graph& g) {
    pin(g, "frame", {kWrench});
    pin(g, "env", {{kNm, kNm, kNm, kNm * unit("m"), kNm * unit("m"), kNm}});
  });
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  // Both ends are given: the ratio between them is what is wrong.
  EXPECT_EQ(c->diags.diagnostics()[0].message,
            "the modulus of 'arm' (unit 'm') contradicts the units of component 5 of the bonds on its two ports");
}

TEST(UnitCheckComponents, MatrixModulusNeedsOneUnitPerPort) {
  // A matrix modulus mixes all components of p2 into each of p1.
  auto c = check_patched(R"(model M {
    Sf frame[2] { f = 0; }
    TF tf { r = [[1, 0], [0, 1]]; }
    Se env[2] { e = 0; }
    bond env -> tf; bond b: tf -> frame;
  })", [](ir::Graph& g) { pin(g, "frame", {{kN, kNm}}); });
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_EQ(c->diags.diagnostics()[0].message,
            "the modulus of 'tf' needs one effort unit on all components of bond 'b', but component 1 is '" +
                kNm.str() + "' and component 0 is 'N'");
  ASSERT_FALSE(c->diags.diagnostics()[0].notes.empty());
  EXPECT_EQ(c->diags.diagnostics()[0].notes[0].message, "'frame' fixes the units of components 1 and 0 of bond 'b'");
}

TEST(UnitCheckComponents, ResistorComponentsShareAUnit) {
  auto c = check_patched(R"(model M {
    param c: N*s/m = 1;
    Sf frame[2] { f = 0; }
    R d[2] { e = c * f; }
    1 v[2];
    bond frame -> v; bond b: v -> d;
  })", [](ir::Graph& g) { pin(g, "frame", {{kN, kNm}}); });
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_EQ(c->diags.diagnostics()[0].message,
            "resistor 'd' needs one effort unit on all components of bond 'b', but component 1 is '" + kNm.str() +
                "' and component 0 is 'N'");
}

// A robot frame: the MTF J_b(q) maps n = 3 joint velocities (two revolute
// joints, one prismatic) to a 6-D twist. Its modulus is no language
// expression, so it pins both ports and has no law.
constexpr const char* kFrame = R"(model M {
  Sf joints[3] { f = 0; }
  1 q[3];
  MTF frame { r = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [0, 0, 0], [0, 0, 0], [0, 0, 0]]; }
  0 w[6];
  Se tool[6] { e = 0; }
  bond bj: joints -> q; bond bq: q -> frame; bond bf: frame -> w; bond bt: w -> tool;
})";

TEST(UnitCheckComponents, NonSquarePinnedTwoPort) {
  auto c = check_patched(kFrame, [](ir::Graph& g) {
    pin(g, "frame", {{kNm, kNm, kN}, kWrench});
    g.elements[static_cast<std::size_t>(testing::element(g, "frame"))].law.reset();
  });
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  EXPECT_EQ(bond(g, "bq").dim, 3);
  EXPECT_EQ(bond(g, "bf").dim, 6);
  EXPECT_EQ(bond(g, "bj").effort_units, (std::vector<Unit>{kNm, kNm, kN}));
  EXPECT_EQ(bond(g, "bq").effort_units, (std::vector<Unit>{kNm, kNm, kN}));
  EXPECT_EQ(bond(g, "bf").effort_units, kWrench);
  EXPECT_EQ(bond(g, "bt").effort_units, kWrench);
  EXPECT_FALSE(bond(g, "bt").effort_unit);
}

TEST(UnitCheckComponents, PinnedTwoPortIgnoresItsLaw) {
  // The same frame with its (uniform, dimensionless) matrix still in place:
  // typed, it would force one unit on each port; pinned, it is not typed.
  auto c = check_patched(kFrame, [](ir::Graph& g) { pin(g, "frame", {{kNm, kNm, kN}, kWrench}); });
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
}

TEST(UnitCheckComponents, PinnedUnitsMustMatchTheDimension) {
  auto c = check_patched(kFrame, [](ir::Graph& g) {
    pin(g, "frame", {{kNm, kNm}, kWrench});
  });
  ASSERT_EQ(codes(*c), (V{"dimension-mismatch"}));
  EXPECT_EQ(c->diags.diagnostics()[0].message,
            "'frame' fixes 2 effort units on port p1, but this bond has dimension 3");
}

TEST(UnitCheckComponents, UniformMultibondKeepsTheScalarMessage) {
  auto c = testing::compile(R"(model M {
    param m: kg = 1;
    input u: V;
    Se a[2] { e = [u, u]; }
    I body[2] { state p: N*s; H = dot(p, p) / (2*m); }
    1 v[2];
    bond a -> v; bond v -> body;
  })", Stage::kUnits);
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_EQ(c->diags.diagnostics()[0].message,
            "'a' needs effort unit 'V' on bond 'b0' (its effort law), but it is 'N'");
}

TEST(UnitCheckComponents, CausalityReportsListMixedUnits) {
  auto c = check_patched(kWrenchChain, [](ir::Graph& g) { pin(g, "frame", {kWrench}); });
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  Causality causality = assign_causality(*c->graph, c->diags);
  std::ostringstream text, json;
  write_causality_text(text, *c->graph, causality);
  write_causality_json(json, *c->graph, causality);
  // Units print by dimension: a torque N*m prints as J.
  EXPECT_NE(text.str().find("([N, N, N, J, J, J], [m/s, m/s, m/s, 1/s, 1/s, 1/s])"), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("(N, m/s)"), std::string::npos) << text.str();
  EXPECT_NE(json.str().find(R"("effort_unit": "mixed")"), std::string::npos) << json.str();
  EXPECT_NE(json.str().find(R"("effort_unit": "N")"), std::string::npos) << json.str();
  std::string s = json.str();
  s.erase(std::remove_if(s.begin(), s.end(), [](char ch) { return ch == ' ' || ch == '\n'; }), s.end());
  EXPECT_NE(s.find(R"("effort_units":["N","N","N","J","J","J"])"), std::string::npos) << json.str();
  EXPECT_NE(s.find(R"("flow_units":["m/s","m/s","m/s","1/s","1/s","1/s"])"), std::string::npos) << json.str();
}

// Component-wise expression typing: a list of scalars may mix units (a
// wrench, a twist), so sources and resistors can be written on frame ports.

const ir::Bond& bond_to(const ir::Graph& g, const std::string& element) {
  int e = testing::element(g, element);
  EXPECT_GE(e, 0) << element;
  return g.bonds[static_cast<std::size_t>(g.elements[static_cast<std::size_t>(e)].bonds.at(0))];
}

std::string first_message(const Compilation& c) {
  return c.diags.diagnostics().empty() ? std::string() : c.diags.diagnostics()[0].message;
}

TEST(UnitCheckExpressions, MixedListSourceFixesItsBondPerComponent) {
  auto c = testing::compile(R"(model M {
    input fx: N; input fy: N; input fz: N; input mx: N*m; input my: N*m; input mz: N*m;
    Se w[6] { e = [fx, fy, fz, mx, my, mz]; }
    Sf wall[6] { f = 0; }
    0 n[6];
    bond w -> n; bond n -> wall;
  })", Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  for (const ir::Bond& b : c->graph->bonds) {
    EXPECT_EQ(b.effort_units, kWrench) << b.name;
    EXPECT_FALSE(b.effort_unit) << b.name;
  }
}

TEST(UnitCheckExpressions, MixedFlowListFixesEffortPerComponent) {
  auto c = testing::compile(R"(model M {
    input v: m/s; input w: 1/s;
    Sf twist[2] { f = [v, w]; }
    Se wall[2] { e = 0; }
    1 j[2];
    bond twist -> j; bond j -> wall;
  })", Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(bond_to(*c->graph, "twist").effort_units, (std::vector<Unit>{kN, kNm}));
}

TEST(UnitCheckExpressions, MixedSourceOnARobotFrameNamesTheComponent) {
  auto c = testing::compile(R"(model M {
    input fx: N; input my: N*m;
    robot iiwa = urdf("models/robots/iiwa14.urdf");
    Se push[6] { e = [fx, fx, fx, fx, my, my]; }
    bond push -> iiwa.frame("iiwa_link_ee");
  })", Stage::kUnits);
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"})) << testing::rendered(*c);
  EXPECT_EQ(first_message(*c), "'push' needs effort unit 'N' on component 3 of bond '" +
                                   bond_to(*c->graph, "push").name + "' (its effort law), but it is '" +
                                   kNm.str() + "'");
}

TEST(UnitCheckExpressions, WrenchSourceOnARobotFrame) {
  auto c = testing::compile(R"(model M {
    input fx: N; input fy: N; input fz: N; input mx: N*m; input my: N*m; input mz: N*m;
    robot iiwa = urdf("models/robots/iiwa14.urdf");
    Se push[6] { e = [fx, fy, fz, mx, my, mz]; }
    bond push -> iiwa.frame("iiwa_link_ee");
  })", Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(bond_to(*c->graph, "push").effort_units, kWrench);
}

constexpr const char* kFrameDamper = R"(model M {
  param bt: N*s/m = 20; param br: N*m*s = 2;
  robot iiwa = urdf("models/robots/iiwa14.urdf") { damping = 0; }
  R ee[6] { e = [bt * f[0], bt * f[1], bt * f[2], br * f[3], br * f[4], br * f[5]]; }
  bond iiwa.frame("iiwa_link_ee") -> ee;
})";

TEST(UnitCheckExpressions, CartesianDamperOnARobotFrame) {
  // f[k] has the unit of component k of the twist: bt*f[0] is N, br*f[3] N*m.
  auto c = testing::compile(kFrameDamper, Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(bond_to(*c->graph, "ee").effort_units, kWrench);
}

TEST(UnitCheckExpressions, CartesianDamperConflictNamesTheComponent) {
  std::string text = kFrameDamper;
  text.replace(text.find("br * f[3]"), 9, "bt * f[3]");
  auto c = testing::compile(text, Stage::kUnits);
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"})) << testing::rendered(*c);
  const Diagnostic& d = c->diags.diagnostics()[0];
  const std::string b = bond_to(*c->graph, "ee").name;
  EXPECT_EQ(d.message, "the law of resistor 'ee' gives '" + (unit("N") / unit("m")).str() +
                           "' for component 3 of its effort, but component 3 of bond '" + b + "' carries '" +
                           kNm.str() + "'");
  ASSERT_GE(d.notes.size(), 2u);
  EXPECT_EQ(d.notes[0].message, "'iiwa.frame_iiwa_link_ee' fixes the units of component 3 of bond '" + b + "'");
}

TEST(UnitCheckExpressions, ComponentwiseResistorLawAloneFixesEachComponent) {
  // Nothing else fixes the bond: E_k^2 = c_k W per component, as for a scalar law.
  auto c = testing::compile(R"(model M {
    param bt: N*s/m = 20; param br: N*m*s = 2;
    R ee[6] { e = [bt * f[0], bt * f[1], bt * f[2], br * f[3], br * f[4], br * f[5]]; }
    port p[6];
    bond p -> ee;
  })", Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(bond_to(*c->graph, "ee").effort_units, kWrench);
}

TEST(UnitCheckExpressions, ComponentwiseResistorReadingAnotherComponentIsChecked) {
  // Component 0 reads f[1]: solved per component, then checked with the units found.
  auto c = testing::compile(R"(model M {
    param bt: N*s/m = 20; param br: N*m*s = 2;
    R ee[2] { e = [bt * f[1], br * f[0]]; }
    port p[2];
    bond p -> ee;
  })", Stage::kUnits);
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"})) << testing::rendered(*c);
  EXPECT_NE(first_message(*c).find("for component 0 of its effort"), std::string::npos) << first_message(*c);
}

TEST(UnitCheckExpressions, ComponentwiseFlowLaw) {
  // f = psi(e) per component: a Cartesian admittance, N -> m/s and N*m -> 1/s.
  auto c = check_patched(R"(model M {
    param gt: m/(N*s) = 0.05; param gr: 1/(N*m*s) = 0.5;
    Sf frame[2] { f = 0; }
    R ad[2] { f = [gt * e[0], gr * e[1]]; }
    1 v[2];
    bond frame -> v; bond v -> ad;
  })", [](ir::Graph& g) { pin(g, "frame", {{kN, kNm}}); });
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(bond_to(*c->graph, "ad").effort_units, (std::vector<Unit>{kN, kNm}));
}

TEST(UnitCheckExpressions, UniformResistorLawStillTiesItsComponents) {
  // e = b f, and a list of b f[k]: one unit for all entries, as before.
  for (const char* law : {"e = c * f;", "e = [c * f[0], c * f[1]];"}) {
    auto c = check_patched(std::string(R"(model M {
      param c: N*s/m = 1;
      Sf frame[2] { f = 0; }
      R d[2] { )") + law + R"( }
      1 v[2];
      bond frame -> v; bond b: v -> d;
    })", [](ir::Graph& g) { pin(g, "frame", {{kN, kNm}}); });
    ASSERT_EQ(codes(*c), (V{"unit-mismatch"})) << law;
    EXPECT_EQ(first_message(*c).rfind("resistor 'd' needs one effort unit on all components of bond 'b'", 0), 0u)
        << first_message(*c);
  }
}

// Sources whose law combines vectors: the result's units per component.
std::unique_ptr<Compilation> source(const std::string& law, const std::string& extra = "") {
  return testing::compile(R"(model M {
    input fx: N; input mx: N*m; input v: m/s; input w: 1/s; param bt: N*s/m = 1; param l: m = 0.5;
    )" + extra + R"(
    Se s[2] { e = )" + law + R"(; }
    Sf wall[2] { f = 0; }
    0 n[2];
    bond s -> n; bond n -> wall;
  })", Stage::kUnits);
}

TEST(UnitCheckExpressions, VectorsAddComponentWise) {
  auto ok = source("[fx, mx] + [fx, l * fx] - [fx, mx]");
  ASSERT_TRUE(ok->ok()) << testing::rendered(*ok);
  EXPECT_EQ(bond_to(*ok->graph, "s").effort_units, (std::vector<Unit>{kN, kNm}));
  auto bad = source("[fx, mx] + [fx, fx]");
  ASSERT_EQ(codes(*bad), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*bad), "cannot add '" + kNm.str() + "' and 'N' in component 1");
  auto scalar = source("[fx, mx] - fx");
  ASSERT_EQ(codes(*scalar), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*scalar), "cannot subtract '" + kNm.str() + "' and 'N' in component 1");
}

TEST(UnitCheckExpressions, ScalarScalesEachComponent) {
  auto c = source("bt * [v, w]");  // N, N/m
  ASSERT_EQ(codes(*c), (V{}));
  EXPECT_EQ(bond_to(*c->graph, "s").effort_units, (std::vector<Unit>{kN, unit("N") / unit("m")}));
  auto d = source("[fx * l, mx] / l");
  ASSERT_TRUE(d->ok()) << testing::rendered(*d);
  EXPECT_EQ(bond_to(*d->graph, "s").effort_units, (std::vector<Unit>{kN, kN}));
  EXPECT_EQ(*bond_to(*d->graph, "s").effort_unit, kN);  // uniform again
}

TEST(UnitCheckExpressions, IndexingAMixedVectorGivesTheComponentsUnit) {
  auto c = source("[[fx, mx][1] / l, [fx, mx][0]]");
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(*bond_to(*c->graph, "s").effort_unit, kN);
}

TEST(UnitCheckExpressions, DotNeedsOneUnitForAllProducts) {
  // A wrench times a twist is power in every component.
  auto ok = source("[dot([fx, mx], [v, w]) / v, fx]");
  ASSERT_TRUE(ok->ok()) << testing::rendered(*ok);
  auto bad = source("[dot([fx, mx], [v, v]) / v, fx]");
  ASSERT_EQ(codes(*bad), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*bad), "the terms of dot() must share a unit, but a[1]*b[1] is '" +
                                     (kNm * unit("m") / unit("s")).str() + "' and a[0]*b[0] is '" +
                                     Unit::watt().str() + "'");
}

TEST(UnitCheckExpressions, NormAndSumOfAMixedVectorAreErrors) {
  for (const char* f : {"norm", "sum"}) {
    auto c = source(std::string("[") + f + "([fx, mx]), fx]");
    ASSERT_EQ(codes(*c), (V{"unit-mismatch"})) << f;
    EXPECT_EQ(first_message(*c), "'" + std::string(f) + "' of a vector whose components have different units ([N, " +
                                     kNm.str() + "]) has no unit");
  }
  auto uniform = source("[norm([fx, fx]), sum([fx, fx])]");
  EXPECT_TRUE(uniform->ok()) << testing::rendered(*uniform);
}

TEST(UnitCheckExpressions, TranscendentalOfAMixedVectorIsAnError) {
  auto c = source("fx * tanh([v / v, w])");
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*c), "the argument of 'tanh' must be dimensionless, not '[1, " + unit("Hz").str() + "]'");
}

TEST(UnitCheckExpressions, MatricesHaveOneUnit) {
  auto c = testing::compile(R"(model M {
    param k: N/m = 1;
    input F: N;
    Se a[2] { e = [F, F]; }
    Se b[2] { e = [F, F]; }
    TF tf { r = [[k, 0], [0, k]]; }
    bond a -> tf -> b;
  })", Stage::kUnits);
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  const Diagnostic& d = c->diags.diagnostics()[0];
  EXPECT_EQ(d.message, "the entries of a matrix must share a unit, but this row has [" + (kN / unit("m")).str() +
                           ", 1]");
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].message.find("write it as a list of scalars"), std::string::npos);
  // Rows of different (uniform) units.
  auto rows = testing::compile(R"(model M {
    param k: N/m = 1; param c: N*s/m = 1;
    input F: N;
    Se a[2] { e = [F, F]; }
    Se b[2] { e = [F, F]; }
    TF tf { r = [[k, k], [c, c]]; }
    bond a -> tf -> b;
  })", Stage::kUnits);
  ASSERT_EQ(codes(*rows), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*rows), "the entries of a matrix must share a unit: '" + (kN * unit("s") / unit("m")).str() +
                                      "' after '" + (kN / unit("m")).str() + "'");
  // A matrix times a mixed vector would add unlike units in each entry.
  auto product = source("[[bt, bt], [bt, bt]] * [v, w]");
  ASSERT_EQ(codes(*product), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*product).rfind("cannot multiply a matrix by a vector whose components have different "
                                          "units",
                                          0),
            0u);
}

TEST(UnitCheckExpressions, MinAndMaxCompareComponentWise) {
  EXPECT_TRUE(source("max([fx, mx], [fx, l * fx])")->ok());
  auto c = source("min([fx, mx], [fx, fx])");
  ASSERT_EQ(codes(*c), (V{"unit-mismatch"}));
  EXPECT_EQ(first_message(*c), "the arguments of 'min' must share a unit: '[N, " + kNm.str() + "]' and 'N'");
}

}  // namespace
}  // namespace bondc
