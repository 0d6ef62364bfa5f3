// The closed-loop runner's parts without a controller: quantities with
// units, the scenario loader, the criteria, and the environment's forces
// against its energies (the plant's energy balance rests on them).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "bondc/closedloop/environment.h"
#include "bondc/closedloop/quantity.h"
#include "bondc/closedloop/report.h"
#include "bondc/closedloop/scenario_loader.h"

namespace bondc::closedloop {
namespace {

namespace fs = std::filesystem;

Unit unit_of(const char* text) {
  std::string error;
  return parse_unit_text(text, error)->unit;
}

TEST(Quantity, ConvertsPrefixedAndCompoundUnitsToSi) {
  std::string error;
  EXPECT_DOUBLE_EQ(*parse_quantity("25 N/mm", unit_of("N/m"), error), 25e3);
  EXPECT_DOUBLE_EQ(*parse_quantity("5 ms", Unit::second(), error), 5e-3);
  EXPECT_DOUBLE_EQ(*parse_quantity("0.5 kg*m^2", unit_of("kg*m^2"), error), 0.5);
  EXPECT_DOUBLE_EQ(*parse_quantity("20 N*s/m", unit_of("kg/s"), error), 20.0);
  EXPECT_NEAR(*parse_quantity("30 deg", Unit::dimensionless(), error), std::numbers::pi / 6, 1e-15);
  EXPECT_DOUBLE_EQ(*parse_quantity("100 1/s", unit_of("rad/s"), error), 100.0);
  EXPECT_DOUBLE_EQ(*parse_quantity("2 1 / ms", unit_of("1/s"), error), 2e3);
}

TEST(Quantity, SaysWhatIsWrong) {
  std::string error;
  EXPECT_FALSE(parse_quantity("1 m", Unit::second(), error));
  EXPECT_EQ(error, "wrong unit: '1 m' is in m, expected s");
  EXPECT_FALSE(parse_quantity("3 furlongs", Unit::second(), error));
  EXPECT_NE(error.find("unknown unit 'furlongs'"), std::string::npos);
  EXPECT_FALSE(parse_quantity("fast", Unit::second(), error));
  EXPECT_FALSE(parse_quantity("2", Unit::second(), error));
  EXPECT_FALSE(parse_quantity("1e400 s", Unit::second(), error));
  EXPECT_FALSE(parse_unit_text("m^", error));
  EXPECT_FALSE(parse_unit_text("m**s", error));
}

// A scenario file in a fresh directory next to a copy of a controller.
fs::path write_scenario(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_scenario_test_" + name);
  fs::create_directories(dir);
  std::ofstream(dir / "c.bg") << "model C {}\n";
  std::ofstream(dir / "s.toml") << text;
  return dir / "s.toml";
}

TEST(ScenarioLoader, ReadsEverySectionInSi) {
  const fs::path file = write_scenario("full", R"(
name = "demo"
[controller]
model = "c.bg"
[controller.params]
k_p = "1.2 kN/m"
zeta = 0.5
[plant]
gravity = [0, 0, "-9.81 m/s^2"]
armature = "0.1 kg*m^2"
viscous_friction = [0.1, 0.2]
joint_limits = false
[control]
period = "5 ms"
duration = 2
q0 = [0, "90 deg"]
[control.noise]
q = 1e-4
seed = 7
[[wrench]]
link = "tool"
force = [0, "-10 N", 0]
start = 1
end = 2
[[plane]]
link = "tool"
normal = [0, 0, 2]
stiffness = "20 N/mm"
[[payload]]
link = "tool"
mass = "500 g"
[[criterion]]
column = "tm_e_flange"
statistic = "rms"
at_most = "5 mm"
after = "0.5 s"
[output]
plots = false
)");
  SourceManager sources;
  DiagnosticEngine diags(sources);
  std::optional<Scenario> s = load_scenario(file.string(), sources, diags);
  std::ostringstream printed;
  diags.print(printed);
  ASSERT_TRUE(s) << printed.str();
  EXPECT_EQ(s->name, "demo");
  EXPECT_EQ(s->out_dir, fs::path("demo"));
  EXPECT_EQ(s->controller.value, file.parent_path() / "c.bg");
  ASSERT_EQ(s->params.size(), 2u);
  EXPECT_EQ(s->params[0].name.value, "k_p");
  EXPECT_DOUBLE_EQ(s->params[0].value, 1200.0);
  EXPECT_TRUE(*s->params[0].unit == unit_of("N/m"));
  EXPECT_FALSE(s->params[1].unit);
  EXPECT_DOUBLE_EQ(s->period, 0.005);
  EXPECT_DOUBLE_EQ(s->duration, 2.0);
  EXPECT_FALSE(s->joint_limits);
  Eigen::VectorXd v;
  EXPECT_TRUE(s->armature->expand(3, v));
  EXPECT_EQ(v, Eigen::Vector3d::Constant(0.1));
  EXPECT_FALSE(s->viscous_friction->expand(3, v));
  EXPECT_TRUE(s->q0->expand(2, v));
  EXPECT_NEAR(v[1], std::numbers::pi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(s->noise_q, 1e-4);
  EXPECT_EQ(s->noise_seed, 7u);
  ASSERT_EQ(s->wrenches.size(), 1u);
  EXPECT_EQ(s->wrenches[0].force, Eigen::Vector3d(0, -10, 0));
  ASSERT_EQ(s->planes.size(), 1u);
  EXPECT_EQ(s->planes[0].normal, Eigen::Vector3d::UnitZ());
  EXPECT_DOUBLE_EQ(s->planes[0].stiffness, 2e4);
  ASSERT_EQ(s->payloads.size(), 1u);
  EXPECT_DOUBLE_EQ(s->payloads[0].mass, 0.5);
  ASSERT_EQ(s->criteria.size(), 1u);
  EXPECT_EQ(s->criteria[0].statistic, Criterion::Statistic::kRms);
  EXPECT_DOUBLE_EQ(*s->criteria[0].at_most, 0.005);
  EXPECT_DOUBLE_EQ(s->criteria[0].after, 0.5);
  EXPECT_FALSE(s->plots);
}

TEST(ScenarioLoader, ReportsEveryProblemOfAFileNotOnlyTheFirst) {
  const fs::path file = write_scenario("many", R"(
[controller]
model = "c.bg"
[control]
period = -1
duration = "1 kg"
[plant]
armature = []
)");
  SourceManager sources;
  DiagnosticEngine diags(sources);
  EXPECT_FALSE(load_scenario(file.string(), sources, diags));
  std::vector<std::string> codes;
  for (const Diagnostic& d : diags.diagnostics()) codes.push_back(d.code);
  EXPECT_EQ(codes, (std::vector<std::string>{"scenario-wrong-type", "scenario-bad-value", "scenario-wrong-unit"}));
}

// engine = "cvode" takes what the robot's bond graph models: gravity, the
// URDF's damping, viscous friction, and a collision stop without brakes.
TEST(ScenarioLoader, CvodeEngineTakesWhatTheBondGraphModels) {
  const fs::path file = write_scenario("cvode", R"(
[controller]
model = "c.bg"
[plant]
engine = "cvode"
gravity = [0, 0, -9.8]
urdf_damping = true
viscous_friction = "0.2 N*m*s"
joint_limits = false
[collision_stop]
brakes = false
)");
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const std::optional<Scenario> s = load_scenario(file.string(), sources, diags);
  std::ostringstream printed;
  diags.print(printed);
  ASSERT_TRUE(s) << printed.str();
  EXPECT_EQ(s->engine.value, PlantEngine::kCvode);
  EXPECT_TRUE(s->urdf_damping);
  ASSERT_TRUE(s->viscous_friction);
  EXPECT_DOUBLE_EQ(s->viscous_friction->values.front(), 0.2);
}

// ... and refuses the rest, each at its key or table (the rotors, the
// default stops and a [[wrench]] are tests/scenarios/cvode-needs-simbody),
// also a run's brakes.
TEST(ScenarioLoader, CvodeEngineRefusesWhatOnlySimbodyModels) {
  const fs::path file = write_scenario("cvode_refused", R"(
[controller]
model = "c.bg"
[plant]
engine = "cvode"
coulomb_friction = 0.5
joint_limits = true
[[plane]]
link = "l"
[[device]]
link = "l"
[[payload]]
link = "l"
mass = 1
[collision_stop]
brakes = true
[[run]]
name = "r"
[run.controller]
model = "c.bg"
[run.collision_stop]
threshold = 10
)");
  SourceManager sources;
  DiagnosticEngine diags(sources);
  EXPECT_FALSE(load_scenario(file.string(), sources, diags));
  std::vector<std::uint32_t> lines;
  for (const Diagnostic& d : diags.diagnostics()) {
    EXPECT_EQ(d.code, "scenario-needs-simbody") << d.message;
    lines.push_back(sources.line_column(d.range.begin).line);
  }
  EXPECT_EQ(lines, (std::vector<std::uint32_t>{7, 6, 8, 10, 12, 16, 21}));
}

// A quantity in a string is checked like a number: "1e400 N/m" is no
// override and no bound.
TEST(ScenarioLoader, QuantitiesInStringsMustBeFinite) {
  const fs::path file = write_scenario("huge", R"(
[controller]
model = "c.bg"
[controller.params]
k_p = "1e400 N/m"
[[criterion]]
column = "x"
at_most = "1e308 km"
)");
  SourceManager sources;
  DiagnosticEngine diags(sources);
  EXPECT_FALSE(load_scenario(file.string(), sources, diags));
  std::vector<std::string> codes;
  for (const Diagnostic& d : diags.diagnostics()) codes.push_back(d.code);
  EXPECT_EQ(codes, (std::vector<std::string>{"non-finite-value", "non-finite-value"}));
}

TEST(WrenchEnvelope, RampsSmoothlyOnAndOff) {
  WrenchLoad w;
  w.start = 1.0;
  w.end = 2.0;
  w.ramp = 0.1;
  EXPECT_EQ(wrench_envelope(w, 0.99), 0.0);
  EXPECT_NEAR(wrench_envelope(w, 1.05), 0.5, 1e-15);
  EXPECT_EQ(wrench_envelope(w, 1.5), 1.0);
  EXPECT_NEAR(wrench_envelope(w, 1.95), 0.5, 1e-15);
  EXPECT_EQ(wrench_envelope(w, 2.01), 0.0);
  // C^1: the slope vanishes where the ramps meet the plateau and zero. The
  // smoothstep's slope within h of either end is at most 6 h / ramp^2,
  // against 1.5 / ramp in the middle of the ramp.
  const double h = 1e-7, bound = 6 * h / (w.ramp * w.ramp);
  EXPECT_NEAR((wrench_envelope(w, 1.05 + h) - wrench_envelope(w, 1.05 - h)) / (2 * h), 1.5 / w.ramp, 1e-6);
  EXPECT_LE(std::abs(wrench_envelope(w, 1.1 + h) - wrench_envelope(w, 1.1 - h)) / (2 * h), bound);
  EXPECT_LE(std::abs(wrench_envelope(w, 1.0 + h) - wrench_envelope(w, 1.0)) / h, bound);
}

TEST(Criteria, EvaluateTheStatisticAfterTheSettlingTime) {
  experiments::Table t;
  t.columns = {"t", "x"};
  for (int k = 0; k <= 10; ++k) t.rows.push_back({0.1 * k, k == 2 ? -5.0 : 1.0 * k});
  Scenario s;
  auto criterion = [&](Criterion::Statistic stat, std::optional<double> most, std::optional<double> least,
                       double after) {
    Criterion c;
    c.column.value = "x";
    c.statistic = stat;
    c.at_most = most;
    c.at_least = least;
    c.after = after;
    s.criteria.push_back(c);
  };
  criterion(Criterion::Statistic::kMax, 10.0, std::nullopt, 0.0);
  criterion(Criterion::Statistic::kMin, std::nullopt, 0.0, 0.0);      // -5 fails
  criterion(Criterion::Statistic::kMin, std::nullopt, 0.0, 0.25);     // after the dip
  criterion(Criterion::Statistic::kMaxAbs, 5.0, std::nullopt, 0.0);   // 10 fails
  criterion(Criterion::Statistic::kFinal, 10.0, 10.0, 0.0);
  criterion(Criterion::Statistic::kRms, 1.0, std::nullopt, 2.0);      // no sample: fails
  const std::vector<CriterionResult> r = evaluate_criteria(s, t);
  ASSERT_EQ(r.size(), 6u);
  EXPECT_TRUE(r[0].pass);
  EXPECT_FALSE(r[1].pass);
  EXPECT_EQ(r[1].value, -5.0);
  EXPECT_TRUE(r[2].pass);
  EXPECT_EQ(r[2].value, 3.0);
  EXPECT_FALSE(r[3].pass);
  EXPECT_TRUE(r[4].pass);
  EXPECT_FALSE(r[5].pass);
  EXPECT_TRUE(std::isnan(r[5].value));
  EXPECT_EQ(r[2].text, "min(x) after 0.25 s >= 0");
}

// The generalised force of an environment element is minus the gradient of
// its energy (for the elastic parts), so the plant balance can count it as
// stored energy: checked by central differences on the planar two-link arm.
TEST(Environment, ForcesAreTheGradientsOfTheStoredEnergies) {
  const std::string urdf = std::string(BONDC_SOURCE_DIR) + "/models/robots/planar_2link.urdf";
  std::string error;
  std::shared_ptr<const validation::SimbodyPlant> robot =
      validation::SimbodyPlant::create(urdf, validation::PlantOptions{}, error);
  ASSERT_TRUE(robot) << error;
  Scenario s;
  PlaneContact wall;
  wall.link.value = "tool";
  wall.origin = Eigen::Vector3d(0.3, 0.0, 0.0);
  wall.normal = Eigen::Vector3d(-1.0, 0.0, 0.0);
  wall.stiffness = 5e3;
  s.planes.push_back(wall);
  Device device;
  device.link.value = "forearm";
  device.params.surface_point = Eigen::Vector3d(0.0, 0.0, 0.3);
  device.params.normal = Eigen::Vector3d::UnitZ();
  s.devices.push_back(device);
  const Eigen::Vector2d lower(-0.5, -1.0), upper(0.5, 1.0);
  const auto elements = make_environment(s, robot, 2, lower, upper);
  ASSERT_EQ(elements.size(), 3u);  // plane, device, joint stops

  // Generalised force: joint torques plus J^T of each link wrench.
  auto generalised = [&](const EnvironmentElement& e, const Eigen::VectorXd& q) {
    validation::ExternalLoads loads;
    e.apply(0.0, q, Eigen::VectorXd::Zero(2), loads);
    Eigen::VectorXd tau = loads.joint_torques.size() ? loads.joint_torques : Eigen::VectorXd::Zero(2);
    for (const auto& w : loads.link_wrenches) {
      Eigen::MatrixXd J;
      EXPECT_TRUE(robot->hybrid_jacobian(q, validation::FrameSpec{w.link, {}}, J));
      tau += J.transpose() * w.world_F.vector();
    }
    return tau;
  };
  int in_contact = 0;
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(0.8, -1.3), Eigen::Vector2d(-0.7, 1.2),
                                  Eigen::Vector2d(0.1, 0.4), Eigen::Vector2d(1.2, 0.6)}) {
    for (const auto& e : elements) {
      const Eigen::VectorXd tau = generalised(*e, q);
      Eigen::VectorXd grad(2);
      for (int i = 0; i < 2; ++i) {
        Eigen::VectorXd a = q, b = q;
        const double h = 1e-7;
        a[i] += h;
        b[i] -= h;
        const Eigen::VectorXd rest = Eigen::VectorXd::Zero(2);
        grad[i] = (e->read(0.0, a, rest).energy - e->read(0.0, b, rest).energy) / (2 * h);
      }
      if (tau.norm() > 0.0) ++in_contact;
      EXPECT_LT((tau + grad).norm(), 1e-5 * (1.0 + tau.norm())) << "q = " << q.transpose();
    }
  }
  EXPECT_GE(in_contact, 3);  // the poses do touch the elements
}

// A payload welded to a link adds its weight to the gravity torques:
// J_com^T (-m g) with J_com the hybrid Jacobian of its centre of mass.
TEST(Payload, AddsItsWeightToTheGravityTorques) {
  const std::string urdf = std::string(BONDC_SOURCE_DIR) + "/models/robots/planar_2link.urdf";
  std::string error;
  validation::PlantOptions bare, loaded;
  loaded.payloads.push_back({"tool", 0.7, Eigen::Vector3d(0.05, 0.02, 0.0), Eigen::Vector3d(1e-3, 2e-3, 3e-3)});
  const auto a = validation::SimbodyPlant::create(urdf, bare, error);
  const auto b = validation::SimbodyPlant::create(urdf, loaded, error);
  ASSERT_TRUE(a && b) << error;
  const Eigen::Vector2d q(0.4, -0.9);
  Eigen::MatrixXd J;
  spatial::SE3 com;
  com.p = loaded.payloads[0].com;
  ASSERT_TRUE(a->hybrid_jacobian(q, validation::FrameSpec{"tool", com}, J));
  const Eigen::Vector3d weight = 0.7 * bare.gravity;
  const Eigen::VectorXd expected = -J.topRows<3>().transpose() * weight;
  EXPECT_LT((b->gravity_torques(q) - a->gravity_torques(q) - expected).norm(), 1e-10);
  // And its mass to the mass matrix.
  EXPECT_GT((b->mass_matrix(q) - a->mass_matrix(q)).norm(), 0.01);
  loaded.payloads[0].link = "no_such_link";
  EXPECT_FALSE(validation::SimbodyPlant::create(urdf, loaded, error));
  EXPECT_NE(error.find("no link 'no_such_link'"), std::string::npos) << error;
}

}  // namespace
}  // namespace bondc::closedloop
