#include "analysis/causality.h"

#include <gtest/gtest.h>

#include "test_support.h"

namespace bondc {
namespace {

using testing::codes;
using testing::compile;
using testing::element;
using V = std::vector<std::string>;

// Element names of a list of element indices.
V names(const ir::Graph& g, const std::vector<int>& elements) {
  V out;
  for (int e : elements) out.push_back(g.elements[std::size_t(e)].name);
  return out;
}

std::string setter(const Compilation& c, int bond) {
  const ir::Graph& g = *c.graph;
  for (std::size_t e = 0; e < g.elements.size(); ++e)
    if (c.causality->sets_effort(g, bond, int(e))) return g.elements[e].name;
  return "";
}

const char* const kRc = R"(model RC {
  param R1: Ohm = 1; param C1: F = 1;
  input u: V;
  Se src { e = u; }
  R res { e = R1 * f; }
  C cap { state q: C; H = q^2 / (2*C1); }
  1 loop;
  bond src -> loop; bond loop -> res; bond loop -> cap;
})";

TEST(Causality, RcCircuitIsIntegral) {
  auto c = compile(kRc);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(names(*c->graph, c->causality->integral), (V{"cap"}));
  EXPECT_TRUE(c->causality->derivative.empty());
  EXPECT_TRUE(c->causality->algebraic_loops.empty());
  EXPECT_EQ(setter(*c, 0), "src");
  EXPECT_EQ(setter(*c, 1), "loop");  // the resistor receives the effort: e = R i
  EXPECT_EQ(setter(*c, 2), "cap");
  EXPECT_EQ(c->causality->stroke_element(*c->graph, 0), element(*c->graph, "loop"));
}

TEST(Causality, RigidlyCoupledInertiasGiveDerivativeCausality) {
  auto c = compile(R"(model Two {
    param J1: kg*m^2 = 1; param J2: kg*m^2 = 2; param n: 1 = 3;
    input tau: N*m;
    Se drive { e = tau; }
    I a { state p: N*m*s; H = p^2 / (2*J1); }
    I b { state p: N*m*s; H = p^2 / (2*J2); }
    1 w1; 1 w2;
    TF gear { r = n; }
    bond drive -> w1; bond w1 -> a; bond w1 -> gear -> w2; bond w2 -> b;
  })");
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(names(*c->graph, c->causality->integral), (V{"a"}));
  EXPECT_EQ(names(*c->graph, c->causality->derivative), (V{"b"}));
  EXPECT_EQ(codes(*c), (V{"derivative-causality"}));
  // The note names the storage whose integral choice forced it.
  EXPECT_NE(c->diags.diagnostics()[0].notes[0].message.find("'a'"), std::string::npos);
}

TEST(Causality, SourceForcesDerivativeCausality) {
  auto c = compile(R"(model M {
    param m: kg = 1;
    input v: m/s;
    Sf s { f = v; }
    I mass { state p: N*s; H = p^2 / (2*m); }
    1 j; bond s -> j; bond j -> mass;
  })");
  ASSERT_TRUE(c->ok());
  EXPECT_EQ(names(*c->graph, c->causality->derivative), (V{"mass"}));
}

TEST(Causality, ResistorBridgeIsAnAlgebraicLoop) {
  auto c = compile(R"(model Net {
    param r: Ohm = 1;
    input u: V;
    Se src { e = u; }
    R r1 { e = r * f; } R r2 { e = r * f; } R r3 { e = r * f; }
    1 s; 0 p;
    bond src -> s; bond s -> r1; bond s -> p; bond p -> r2; bond p -> r3;
  })");
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  ASSERT_EQ(c->causality->algebraic_loops.size(), 1u);
  EXPECT_EQ(c->graph->elements[std::size_t(c->causality->algebraic_loops[0].resistor)].name, "r1");
  EXPECT_GE(c->causality->algebraic_loops[0].bonds.size(), 3u);
  EXPECT_EQ(codes(*c), (V{"algebraic-loop"}));
}

TEST(Causality, TwoEffortSourcesOnAZeroJunctionConflict) {
  auto c = compile(R"(model M {
    input u: V;
    Se a { e = u; } Se b { e = u; }
    0 n; bond a -> n; bond b -> n;
  })");
  EXPECT_EQ(codes(*c), (V{"causal-conflict"}));
  EXPECT_EQ(c->causality->conflicts, 1);
  // The error is at the second source and its note names the first.
  const Diagnostic& d = c->diags.diagnostics()[0];
  EXPECT_NE(d.message.find("'b'"), std::string::npos);
  ASSERT_EQ(d.notes.size(), 1u);
  EXPECT_NE(d.notes[0].message.find("'a'"), std::string::npos);
}

TEST(Causality, TwoFlowSourcesOnAOneJunctionConflict) {
  auto c = compile(R"(model M {
    input i: A;
    Sf a { f = i; } Sf b { f = i; }
    1 n; bond a -> n; bond n -> b;
  })");
  EXPECT_EQ(codes(*c), (V{"causal-conflict"}));
}

TEST(Causality, GyratorPassesFlowToEffort) {
  auto d = compile(testing::kDcMotor);
  ASSERT_TRUE(d->ok()) << testing::rendered(*d);
  EXPECT_EQ(names(*d->graph, d->causality->integral), (V{"coil", "rotor"}));
  const ir::Graph& g = *d->graph;
  int gy = element(g, "g");
  const ir::Element& el = g.elements[std::size_t(gy)];
  // A gyrator sets the effort on both ports or on neither.
  EXPECT_EQ(d->causality->sets_effort(g, el.bonds[0], gy), d->causality->sets_effort(g, el.bonds[1], gy));
}

TEST(Causality, MultibondsGetOneStroke) {
  auto c = compile(R"(model Planar {
    param m: kg = 1; param k: N/m = 1;
    I mass[2] { state p: N*s; H = dot(p, p) / (2*m); }
    C spring[2] { state x: m; H = 0.5 * k * dot(x, x); }
    1 v; bond v -> mass; bond v -> spring;
  })");
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(c->causality->integral.size(), 2u);
  for (Causality::End e : c->causality->effort_setter) EXPECT_NE(e, Causality::End::kUnassigned);
}

TEST(Causality, EveryBondIsAssignedInALongChain) {
  // A ladder of 2000 mass-spring cells: all storage integral, no loops.
  std::string text = "model Chain {\n param m: kg = 1; param k: N/m = 1; param b: N*s/m = 1;\n input F: N;\n"
                     " Se src { e = F; }\n";
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    std::string s = std::to_string(i);
    text += " 1 v" + s + "; I m" + s + " { state p: N*s; H = p^2/(2*m); } R r" + s + " { e = b*f; } 0 n" + s +
            "; C k" + s + " { state x: m; H = 0.5*k*x^2; }\n";
    text += " bond v" + s + " -> m" + s + "; bond v" + s + " -> r" + s + "; bond v" + s + " -> n" + s + "; bond n" + s +
            " -> k" + s + ";\n";
    if (i + 1 < n) text += " bond n" + s + " -> v" + std::to_string(i + 1) + ";\n";
  }
  text += " bond src -> v0;\n}\n";
  auto c = compile(text);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c).substr(0, 2000);
  EXPECT_EQ(c->causality->integral.size(), std::size_t(2 * n));
  EXPECT_TRUE(c->causality->derivative.empty());
  EXPECT_TRUE(c->causality->algebraic_loops.empty());
  for (Causality::End e : c->causality->effort_setter) EXPECT_NE(e, Causality::End::kUnassigned);
}

}  // namespace
}  // namespace bondc
