#include <gtest/gtest.h>

#include <functional>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "bondc/robot/robot_model.h"
#include "test_support.h"

namespace bondc {
namespace {

using testing::codes;
using testing::compile;
using testing::element;
using V = std::vector<std::string>;

TEST(Elaborate, ResolvesAFlatModel) {
  auto c = compile(R"(model M {
    param k: N/mm = 2;
    Se push { e = k * 0.001 * 1; }
    C s { state x: m = 10 * 1; H = 0.5 * k * x^2; }
    1 v;
    bond push -> v -> s;
  })", Stage::kElaborate);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  EXPECT_EQ(g.params[0].value, 2000.0);  // N/mm to N/m
  EXPECT_EQ(g.elements.size(), 3u);
  EXPECT_EQ(g.bonds.size(), 2u);
  int s = element(g, "s");
  ASSERT_TRUE(g.elements[std::size_t(s)].state);
  EXPECT_EQ(g.elements[std::size_t(s)].state->initial[0], 10.0);
  EXPECT_EQ(g.bonds[0].tail, element(g, "push"));
  EXPECT_EQ(g.bonds[1].head, s);
}

TEST(Elaborate, UndefinedAndDuplicateNames) {
  auto c = compile(R"(model M {
    param k: N/m = 1;
    param k: N/m = 2;
    C s { state x: m; H = kk * x^2; }
    bond s -> nowhere;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"duplicate-name", "undefined-name", "undefined-name"}));
}

TEST(Elaborate, PortCountOfOnePortElements) {
  auto c = compile(R"(model M {
    C s { state x: m; H = x^2; }
    0 a; 0 b;
    bond a -> s;
    bond b -> s;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"port-count"}));
}

TEST(Elaborate, TwoPortsTakeP1InAndP2Out) {
  auto c = compile(R"(model M {
    param n: 1 = 2;
    TF tf { r = n; }
    0 a; 0 b; 0 x; 0 y;
    bond a -> tf;
    bond tf -> b;
    TF u { r = n; }
    bond u.p2 -> x;
    bond y -> u.p1;
  })", Stage::kElaborate);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  const ir::Element& t = g.elements[std::size_t(element(g, "tf"))];
  EXPECT_EQ(g.bonds[std::size_t(t.bonds[0])].tail, element(g, "a"));
  EXPECT_EQ(g.bonds[std::size_t(t.bonds[1])].head, element(g, "b"));
  const ir::Element& u = g.elements[std::size_t(element(g, "u"))];
  EXPECT_EQ(g.bonds[std::size_t(u.bonds[1])].head, element(g, "x"));
}

TEST(Elaborate, ConstantElementsRejectSignals) {
  auto c = compile(R"(model M {
    input u: 1;
    TF tf { r = u; }
    0 a; 0 b;
    bond a -> tf -> b;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"modulated-constant-element"}));
}

TEST(Elaborate, UnconnectedPortsAreErrors) {
  auto c = compile(R"(model M {
    C s { state x: m; H = x^2; }
    TF tf { r = 2; }
    0 j;
    bond j -> tf;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"unconnected-port", "unconnected-port"}));
}

TEST(Elaborate, FieldsAreChecked) {
  auto c = compile(R"(model M {
    C s { H = 1; }
    R r { k = 2; }
    0 j { e = 1; }
    bond j -> s; bond j -> r;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"missing-field", "unknown-field", "missing-field", "unknown-field"}));
}

TEST(Elaborate, SubmodelInstancesAreInlinedAndPortsJoined) {
  auto c = compile(R"(
    model Spring {
      param k: N/m = 1;
      port a;
      C s { state x: m; H = 0.5 * k * x^2; }
      bond a -> s;
    }
    model Top {
      Sf v { f = 0; }
      1 j;
      Spring left { k = 10; }
      Spring right;
      bond v -> j;
      bond j -> left.a;
      bond j -> right.a;
    })", Stage::kElaborate);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  EXPECT_EQ(g.instances.size(), 2u);
  EXPECT_EQ(g.elements.size(), 4u);  // ports are joined away
  EXPECT_EQ(g.bonds.size(), 3u);
  int left = element(g, "left.s");
  int right = element(g, "right.s");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_EQ(g.bonds[std::size_t(g.elements[std::size_t(left)].bonds[0])].tail, element(g, "j"));
  EXPECT_EQ(g.params[0].name, "left.k");
  EXPECT_EQ(g.params[0].value, 10.0);
  EXPECT_EQ(g.params[1].value, 1.0);
  EXPECT_EQ(g.elements[std::size_t(left)].instance, 0);
}

TEST(Elaborate, PortDirectionMustPassThrough) {
  auto c = compile(R"(
    model Sub { port a; 0 j; C s { state x: m; H = x^2; } bond j -> a; bond j -> s; }
    model Top { 0 k; Sub x; bond k -> x.a; Sf v { f = 0; } bond v -> k; })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"port-direction"}));
}

TEST(Elaborate, UnknownKindsModelsAndPorts) {
  auto c = compile(R"(
    model Sub { port a; 0 j; bond a -> j; }
    model Top { Spring s; Sub x { q = 1; } 0 j; bond j -> x.b; })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"unknown-kind", "unknown-parameter", "unknown-port", "unconnected-port"}));
}

TEST(Elaborate, RecursiveInstantiationIsAnError) {
  auto c = compile("model A { port p; A inner; bond p -> inner.p; }", Stage::kElaborate);
  EXPECT_EQ(codes(*c)[0], "recursive-instance");
}

TEST(Elaborate, MultibondDimensionsPropagateThroughJunctions) {
  auto c = compile(R"(model M {
    I m[2] { state p: N*s; H = dot(p, p); }
    C s[2] { state x: m; H = dot(x, x); }
    1 v;
    bond v -> m; bond v -> s;
  })", Stage::kElaborate);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  for (const ir::Bond& b : c->graph->bonds) EXPECT_EQ(b.dim, 2);
  EXPECT_EQ(c->graph->elements[std::size_t(element(*c->graph, "v"))].dim, 2);
}

TEST(Elaborate, DimensionMismatch) {
  auto c = compile(R"(model M {
    I m[2] { state p: N*s; H = dot(p, p); }
    C s[3] { state x: m; H = dot(x, x); }
    1 v;
    bond v -> m; bond v -> s;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"dimension-mismatch"}));
}

TEST(Elaborate, MatrixModulusFixesBothDimensions) {
  auto c = compile(R"(model M {
    MTF J { r = [[1, 0], [0, 1], [1, 1]]; }
    0 a; 0 b;
    bond a -> J -> b;
    C s[2] { state x: m; H = dot(x, x); }
    C w[3] { state x: m; H = dot(x, x); }
    bond a -> s; bond b -> w;
  })", Stage::kElaborate);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(c->graph->bonds[0].dim, 2);
  EXPECT_EQ(c->graph->bonds[1].dim, 3);
}

// A robot becomes a 1-junction on its joint velocities with the (q, p)
// storage pair, the URDF's damping and one MTF per frame port.
TEST(Elaborate, RobotBecomesJunctionStorageDamperAndFrames) {
  auto c = compile(R"(model M {
    robot iiwa = urdf("models/robots/iiwa14.urdf") { q0 = [0, 0.5, 0, -1, 0, 0.5, 0]; }
    R ee_damper[6] { e = 10 * f; }
    bond iiwa.frame("iiwa_link_ee") -> ee_damper;
  })", Stage::kElaborate);
  ASSERT_TRUE(c->graph) << testing::rendered(*c);
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  ASSERT_EQ(g.robots.size(), 1u);
  const ir::Robot& r = g.robots[0];
  const auto& el = [&](int i) -> const ir::Element& { return g.elements[std::size_t(i)]; };
  EXPECT_EQ(el(r.junction).kind, ir::ElementKind::kOne);
  EXPECT_EQ(el(r.junction).name, "iiwa");
  EXPECT_EQ(el(r.q_storage).kind, ir::ElementKind::kC);
  EXPECT_EQ(el(r.p_storage).kind, ir::ElementKind::kI);
  ASSERT_GE(r.damper, 0);
  EXPECT_EQ(el(r.damper).kind, ir::ElementKind::kR);
  EXPECT_EQ(el(r.q_storage).state->initial, (std::vector<double>{0, 0.5, 0, -1, 0, 0.5, 0}));
  // Joint junction: q, p, damper and the frame's MTF.
  EXPECT_EQ(el(r.junction).bonds.size(), 4u);
  int frame = -1;
  for (std::size_t i = 0; i < g.elements.size(); ++i)
    if (!g.elements[i].robot_frame.empty()) frame = int(i);
  ASSERT_GE(frame, 0);
  EXPECT_EQ(el(frame).robot_frame, "iiwa_link_ee");
  EXPECT_EQ(g.bonds[std::size_t(el(frame).bonds[0])].dim, 7);  // joint velocities in
  EXPECT_EQ(g.bonds[std::size_t(el(frame).bonds[1])].dim, 6);  // body twist out
}

TEST(Elaborate, RobotWithoutDampingHasNoDamper) {
  auto c = compile(R"(model M {
    robot arm = urdf("models/robots/planar_2link.urdf") { damping = 0; gravity = [0, -9.81, 0]; }
  })", Stage::kElaborate);
  ASSERT_TRUE(c->graph) << testing::rendered(*c);
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_EQ(c->graph->robots[0].damper, -1);
  EXPECT_EQ(c->graph->robots[0].gravity[1], -9.81);
}

TEST(Elaborate, FrameOffsetAddsAFrame) {
  auto c = compile(R"(model M {
    robot iiwa = urdf("models/robots/iiwa14.urdf");
    Se contact[6] { e = 0; }
    bond contact -> iiwa.frame("iiwa_link_7", [0, 0, 0.1]);
  })", Stage::kElaborate);
  ASSERT_TRUE(c->graph) << testing::rendered(*c);
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
  EXPECT_NE(c->graph->robots[0].model->find_frame("iiwa_link_7_offset1"), nullptr);
}

TEST(Elaborate, RobotErrorsNameTheFileAndElement) {
  auto c = compile(R"(model M {
    robot a = urdf("no/such.urdf");
    robot iiwa = urdf("models/robots/iiwa14.urdf") { stiffness = 1; q0 = [1, 2]; }
    Se w[6] { e = 0; }
    bond w -> iiwa.frame("iiwa_link_8");
    bond w -> iiwa.joints;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"bad-urdf", "unknown-field", "shape-mismatch", "unknown-frame", "unknown-port"}))
      << testing::rendered(*c);
}

TEST(Elaborate, LawsReadStatesOfElementsDeclaredLater) {
  auto c = compile(R"(model M {
    Se fb { e = -mass.p; }
    I mass { state p: N*s; H = p^2 / 2; }
    1 v;
    bond fb -> v -> mass;
  })", Stage::kElaborate);
  EXPECT_TRUE(c->ok()) << testing::rendered(*c);
}

TEST(Elaborate, EnergyTankGuardsAStorage) {
  auto c = compile(R"(model M {
    param E0: mJ = 500;
    param k: N/m = 10 in [0, inf];
    guard tank T { x0 = sqrt(2 * E0); T_min = 100 * 1e-3; T_max = inf; }
    C spring { state x: m; H = k * x^2 / 2; guard = T; }
    I mass { state p: N*s; H = p^2 / 2; }
  })", Stage::kElaborate);
  ASSERT_TRUE(c->graph);
  const ir::Graph& g = *c->graph;
  ASSERT_EQ(g.guards.size(), 1u);
  EXPECT_EQ(g.guards[0].name, "T");
  EXPECT_DOUBLE_EQ(g.guards[0].x0, 1.0);     // sqrt(2 * 0.5 J)
  EXPECT_DOUBLE_EQ(g.guards[0].T_min, 0.1);  // a plain number is in J
  EXPECT_EQ(g.guards[0].T_max, std::numeric_limits<double>::infinity());
  EXPECT_EQ(g.elements[std::size_t(element(g, "spring"))].guard, 0);
  EXPECT_EQ(g.elements[std::size_t(element(g, "mass"))].guard, -1);
  EXPECT_FALSE(g.params[0].has_range);
  EXPECT_TRUE(g.params[1].has_range);
}

TEST(Elaborate, GuardFieldsAndReferencesAreChecked) {
  auto c = compile(R"(model M {
    param k: N/m = 10;
    guard tank T { x0 = 1; T_min = 0.1; }
    guard valve V { x0 = 1; }
    guard tank U { x0 = 1 * k; T_min = 0.1; T_max = 1; level = 2; }
    C spring { state x: m; H = k * x^2 / 2; guard = k; }
    C other { state y: m; H = k * y^2 / 2; guard = W; }
    R damper { e = k * f; guard = T; }
    1 j;
    bond j -> spring; bond j -> other; bond j -> damper;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"missing-field", "unknown-kind", "unknown-field", "unit-mismatch", "bad-guard",
                          "undefined-name", "unknown-field"}));
}

TEST(Elaborate, ParameterRangesAndValues) {
  auto c = compile(R"(model M {
    param k: N/m = 5 in [0, 1];
    param b: N*s/m = 1 in [2, 1];
    param m: kg = 2 * k;
  })", Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"value-out-of-range", "bad-range", "unit-mismatch"}));
}

// An override or default that reads parameters binds to them: the laws
// read those parameters (with their ranges), and no copy of their value is
// a parameter of its own.
TEST(Elaborate, ValuesThatReadParametersBindToThem) {
  auto c = compile(R"(
    model Damper { param c: N*s/m = 1; param c2: N*s/m = 2 * c; port a; R d { e = (c + c2) * f; } bond a -> d; }
    model Stage { param cs: N*s/m = 1; port a; Damper inner { c = cs; } bond a -> inner.a; }
    model Top {
      param c_top: N*s/m = 3 in [-1, 5];
      param fixed: N*s/m = 4;
      Sf v { f = 0; }
      1 j;
      Stage s { cs = c_top; }
      Damper plain { c = 7; }
      bond v -> j;
      bond j -> s.a;
      bond j -> plain.a;
    })", Stage::kElaborate);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  std::vector<std::string> names;
  for (const ir::Param& p : g.params) names.push_back(p.name);
  EXPECT_EQ(names, (V{"c_top", "fixed", "plain.c"}));
  // s.inner.d: e = (c_top + 2 * c_top) * f.
  const ir::Expr& law = *g.elements[std::size_t(element(g, "s.inner.d"))].law;
  const ir::Expr& sum = law.args[0];
  ASSERT_EQ(sum.args[0].kind, ir::Expr::Kind::kParam);
  EXPECT_EQ(sum.args[0].index, 0);
  ASSERT_EQ(sum.args[1].args[1].kind, ir::Expr::Kind::kParam);
  EXPECT_EQ(sum.args[1].args[1].index, 0);
  EXPECT_EQ(g.params[2].value, 7.0);
}

TEST(Elaborate, BuiltinNamesAreReserved) {
  auto c = compile("model M { param t: s = 1; input pi: 1; param inf: 1 = 1; Se e { e = 1; } C c { state f: m; H = 1; } }",
                   Stage::kElaborate);
  V all = codes(*c);
  EXPECT_EQ(std::count(all.begin(), all.end(), "reserved-name"), 5) << testing::rendered(*c);
}

TEST(Elaborate, NonFiniteValuesAreRejected) {
  auto c = compile("model M { param a: 1 = 0/0; param b: 1 = -1/0; param c: 1 = 1 in [0/0, 1]; param d: 1 = 1 in [-inf, inf]; }",
                   Stage::kElaborate);
  EXPECT_EQ(codes(*c), (V{"non-finite-value", "non-finite-value", "bad-range"}));
}

// Deep but not recursive hierarchies hit the depth limit, named as such.
TEST(Elaborate, InstanceDepthLimitIsNotRecursion) {
  std::string text = "model L0 { port a; R r { e = f; } bond a -> r; }\n";
  for (int i = 1; i <= 70; ++i)
    text += "model L" + std::to_string(i) + " { port a; L" + std::to_string(i - 1) + " sub; bond a -> sub.a; }\n";
  text += "model Top { Se s { e = 1; } L70 chain; bond s -> chain.a; }\n";
  auto c = compile(text, Stage::kElaborate);
  ASSERT_FALSE(codes(*c).empty());
  EXPECT_EQ(codes(*c)[0], "instance-depth-limit");
}

// `start.x` (y, z) in a CartesianSpring's position is its frame's position
// at q0, in metres; elsewhere it is no name.
TEST(Elaborate, SpringPositionsMayBeRelativeToTheStartPose) {
  const std::string robot = "robot arm = urdf(\"models/robots/planar_2link.urdf\") { q0 = [0.3, -0.6]; damping = 0; }\n";
  auto c = compile("model M {\n  param w: 1/s = 2; param A: m = 0.1;\n" + robot +
                       "  CartesianSpring s { K_p = [100, 100, 100]; K_eps = [0, 0, 0];\n"
                       "    position = [start.x + A * sin(w * t), start.y, start.z - A]; }\n"
                       "  1 j; bond arm.frame(\"tool\") -> j; bond j -> s;\n"
                       "  GravityCompensation g; bond g -> arm;\n}\n",
                   Stage::kUnits);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c);
  const ir::Graph& g = *c->graph;
  const ir::Element& s = g.elements[std::size_t(element(g, "s"))];
  const ir::Expr* position = nullptr;
  for (const auto& [name, expr] : s.controller_fields)
    if (name == "position") position = &expr;
  ASSERT_NE(position, nullptr);
  const robot::RobotModel& model = *g.robots.front().model;
  const spatial::SE3 pose = model.frame_pose(*model.find_frame("tool"), {0.3, -0.6});
  std::vector<double> starts;
  std::function<void(const ir::Expr&)> collect = [&](const ir::Expr& e) {
    if (e.is_start_position()) starts.push_back(e.number);
    for (const ir::Expr& a : e.args) collect(a);
  };
  collect(*position);
  EXPECT_EQ(starts, (std::vector<double>{pose.p.x(), pose.p.y(), pose.p.z()}));
  EXPECT_GT(pose.p.norm(), 0.1);

  auto outside = compile("model M { port p; R r { e = start.x * f; } bond p -> r; }", Stage::kElaborate);
  EXPECT_EQ(codes(*outside), (V{"undefined-name"})) << testing::rendered(*outside);
  auto bad = compile("model M {\n" + robot +
                         "  CartesianSpring s { K_p = [1, 1, 1]; K_eps = [0, 0, 0]; position = [start.w, 0, 0]; }\n"
                         "  1 j; bond arm.frame(\"tool\") -> j; bond j -> s;\n}\n",
                     Stage::kElaborate);
  EXPECT_EQ(codes(*bad), (V{"undefined-name"})) << testing::rendered(*bad);
}

class ImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("bondc_import_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "lib");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(ImportTest, ImportsAreRelativeToTheImportingFile) {
  write("lib/cell.bg", "model Cell { param k: N/m = 1; port a; C s { state x: m; H = k * x^2; } bond a -> s; }");
  std::string top = write("top.bg", "import \"lib/cell.bg\";\nmodel Top { Sf v { f = 0; } Cell c; bond v -> c.a; }");
  Compilation c(0);
  EXPECT_TRUE(run_pipeline(c, top, {})) << testing::rendered(c);
  EXPECT_EQ(c.sources.file_count(), 2u);
}

TEST_F(ImportTest, CyclesAreReportedWithTheChain) {
  write("a.bg", "import \"b.bg\";\nmodel A { 0 j; }");
  write("b.bg", "import \"c.bg\";\nmodel B { 0 j; }");
  write("c.bg", "import \"a.bg\";\nmodel C { 0 j; }");
  Compilation c(0);
  run_pipeline(c, (dir_ / "a.bg").string(), {});
  ASSERT_EQ(codes(c), (V{"import-cycle"}));
  EXPECT_EQ(c.diags.diagnostics()[0].notes.size(), 3u);  // two "imported from here" and the advice
}

TEST_F(ImportTest, MissingImport) {
  std::string top = write("top.bg", "import \"missing.bg\";\nmodel Top { 0 j; }");
  Compilation c(0);
  run_pipeline(c, top, {});
  EXPECT_EQ(codes(c), (V{"import-not-found"}));
}

}  // namespace
}  // namespace bondc
