// `bondc run` on the Franka Panda, the way a user runs it: the bundled
// scenarios (models/scenarios/panda_*.toml) started from a directory
// outside the repository. Each run must
// pass its own criteria (exit 0), write its files and plots, and its log
// must show what the controllers promise: tracking, energy balances that
// close, and for the energy budget L_c <= 1.01 L_max (sec. 4.3). The
// robot's own bond graph on CVODE (panda_cvode.toml) must agree with its
// URDF on Simbody.

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bondc/experiments/table.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;

struct RunOutcome {
  int status = -1;
  std::string out;
  bondc::experiments::Table table;
  fs::path dir;
};

// Where the runs write, outside the repository.
const bondc::testing::ScratchDir& g_work = bondc::testing::scratch_dir("bondc_panda_runs");
fs::path work_dir() { return g_work.path(); }

bondc::experiments::Table read_csv(const fs::path& file) {
  bondc::experiments::Table t;
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return t;
  std::istringstream header(line);
  for (std::string c; std::getline(header, c, ',');) t.columns.push_back(c);
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::vector<double> values;
    for (std::string v; std::getline(row, v, ',');) values.push_back(std::strtod(v.c_str(), nullptr));
    t.rows.push_back(std::move(values));
  }
  return t;
}

// From outside the repository, by the scenario's absolute path, with the
// system's c++: the runs of one model, and the next build tree's tests,
// share its compiled controller through the user's cache. `name` is the
// scenario's (its output folder's).
RunOutcome run_file(const fs::path& scenario, const std::string& name, const std::string& options) {
  RunOutcome r;
  r.dir = work_dir() / name;
  const fs::path log = work_dir() / (name + ".log");
  const std::string command = "cd '" + work_dir().string() + "' && '" + BONDC_EXE + "' run '" + scenario.string() +
                              "' " + options + " >'" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::ostringstream s;
  s << in.rdbuf();
  r.out = s.str();
  r.table = read_csv(r.dir / "run.csv");
  return r;
}

// A bundled scenario, models/scenarios/NAME.toml.
RunOutcome run_scenario(const std::string& name, const std::string& options = "") {
  return run_file(fs::path(BONDC_SOURCE_DIR) / "models" / "scenarios" / (name + ".toml"), name, options);
}

double max_of(const bondc::experiments::Table& t, const char* column) {
  const std::vector<double> v = t.column(column);
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(v.begin(), v.end());
}
double min_of(const bondc::experiments::Table& t, const char* column) {
  const std::vector<double> v = t.column(column);
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::min_element(v.begin(), v.end());
}

void expect_outputs(const RunOutcome& r) {
  for (const char* file : {"run.csv", "summary.md", "manifest.csv", "task_errors.png", "energies.png"})
    EXPECT_TRUE(fs::exists(r.dir / file)) << file << "\n" << r.out;
}

TEST(PandaClosedLoop, CartesianImpedanceTracksAndYieldsToAPush) {
  const RunOutcome r = run_scenario("panda_cartesian_impedance");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_outputs(r);
  ASSERT_EQ(r.table.rows.size(), 4001u);  // 4 s at 1 ms, both ends
  // The 10 N push on a k_p = 800 N/m spring: about 12.5 mm of yield while
  // it acts (t in [2.6, 3.4] s, after the ramp), back within 2 mm after.
  const std::vector<double> t = r.table.column("t"), e = r.table.column("tm_e_flange");
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] > 3.0 && t[k] < 3.4) {
      EXPECT_NEAR(e[k], 10.0 / 800.0, 2e-3) << "t = " << t[k];
    }
    if (t[k] > 3.9) {
      EXPECT_LT(e[k], 2e-3) << "t = " << t[k];
    }
  }
  // A passive controller: what it received plus what the moving
  // equilibrium supplied covers the change of its storage.
  EXPECT_GE(min_of(r.table, "controller_balance"), -1e-9);
  // The plant: the drives' and the push's work is the change of energy
  // plus the friction's dissipation (>= 0), to the integrator's accuracy.
  EXPECT_GE(min_of(r.table, "plant_balance"), -1e-6);
  EXPECT_GT(r.table.column("plant_balance").back(), 0.0);
  EXPECT_NE(r.out.find("pass max(tm_e_flange)"), std::string::npos) << r.out;
}

TEST(PandaClosedLoop, NullspaceHierarchyTracksTheMainTask) {
  const RunOutcome r = run_scenario("panda_nullspace");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_outputs(r);
  // The flange returns to its start after the stroke, within 2 mm.
  EXPECT_LT(r.table.column("tm_e_flange").back(), 2e-3);
  EXPECT_GE(min_of(r.table, "plant_balance"), -1e-6);
}

TEST(PandaClosedLoop, EnergyBudgetBoundsTheControlledEnergyAtAWall) {
  const RunOutcome r = run_scenario("panda_energy_budget");
  ASSERT_EQ(r.status, 0) << r.out;
  expect_outputs(r);
  const double L_max = 0.3;  // J, panda_energy_budget.bg
  EXPECT_LE(max_of(r.table, "tm_l_c"), 1.01 * L_max);
  // It does reach the bound, and the wall is touched.
  EXPECT_GT(max_of(r.table, "tm_l_c"), 0.9 * L_max);
  EXPECT_GT(max_of(r.table, "contact_force"), 1.0);
  EXPECT_GE(min_of(r.table, "plant_balance"), -1e-6);
}

// A second run of an unchanged scenario reuses the compiled controller
// (the cache itself, shared with bondc simulate, is tested by counting
// compiler calls in Cli.SimulateReusesTheCompiledModelUntilItChanges); a
// failed criterion is exit status 1.
TEST(PandaClosedLoop, ReusesTheCompiledControllerAndFailsOnACriterion) {
  // 0.2 s into the stroke the flange is still 1.5 cm behind: the scenario's
  // final-error criterion (<= 2 mm) fails.
  const RunOutcome first = run_scenario("panda_cartesian_impedance", "--duration 0.2 --no-plots");
  EXPECT_EQ(first.status, 1) << first.out;
  EXPECT_NE(first.out.find("FAIL final(tm_e_flange)"), std::string::npos) << first.out;
  const RunOutcome second = run_scenario("panda_cartesian_impedance", "--duration 0.2 --no-plots");
  EXPECT_EQ(second.status, 1);
  EXPECT_EQ(second.out.find("compiling the controller"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("(controller from the cache)"), std::string::npos) << second.out;
  EXPECT_EQ(second.table.rows.size(), 201u);
}

// panda_cvode.toml (the robot's own bond graph on CVODE) as NAME.toml in
// the work directory, on `engine`, with `control` added to its [control].
fs::path variant_of_panda_cvode(const std::string& name, const std::string& engine, const std::string& control = "") {
  std::ifstream in(fs::path(BONDC_SOURCE_DIR) / "models" / "scenarios" / "panda_cvode.toml");
  std::ostringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::vector<std::pair<std::string, std::string>> edits{
      {"\nengine = \"cvode\"", "\nengine = \"" + engine + "\""},
      {"\nname = \"panda_cvode\"", "\nname = \"" + name + "\""},
      {"\"../bondgraphs/", "\"" + std::string(BONDC_SOURCE_DIR) + "/models/bondgraphs/"},
      {"\n[control]\n", "\n[control]\n" + control}};
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const fs::path file = work_dir() / (name + ".toml");
  std::ofstream(file) << text;
  return file;
}

// The largest |a - b| over the rows of two logs, in columns PREFIX1..PREFIX7.
double max_difference(const bondc::experiments::Table& a, const bondc::experiments::Table& b, const char* prefix) {
  double worst = 0.0;
  for (int i = 1; i <= 7; ++i) {
    const std::string column = prefix + std::to_string(i);
    const std::vector<double> x = a.column(column), y = b.column(column);
    EXPECT_EQ(x.size(), y.size()) << column;
    for (std::size_t k = 0; k < std::min(x.size(), y.size()); ++k) worst = std::max(worst, std::abs(x[k] - y[k]));
  }
  return worst;
}

// The Panda's own bond graph on CVODE and its URDF on Simbody under the
// same controller: both integrators at a relative accuracy of 1e-10 (the
// scenario's), the joint trajectories agree to 1e-7 rad and the joint
// velocities to 2e-7 rad/s over 1 s. The difference is the integrators'
// error, not the models': it scales with the accuracy (in q: 1e-6 rad at
// 1e-8, 1.3e-8 at 1e-10, 1.2e-10 at 1e-12; in q': 2.3e-8 rad/s at 1e-10),
// so the bounds leave a factor of about 8. The plant's energy balance
// closes on CVODE too: friction only dissipates.
TEST(PandaClosedLoop, CvodePlantAgreesWithSimbody) {
  const RunOutcome cvode = run_scenario("panda_cvode", "--no-plots");
  ASSERT_EQ(cvode.status, 0) << cvode.out;
  EXPECT_NE(cvode.out.find("the robot's bond graph on CVODE"), std::string::npos) << cvode.out;
  const RunOutcome simbody =
      run_file(variant_of_panda_cvode("panda_cvode_simbody", "simbody"), "panda_cvode_simbody", "--no-plots");
  ASSERT_EQ(simbody.status, 0) << simbody.out;
  EXPECT_EQ(simbody.out.find("CVODE"), std::string::npos) << simbody.out;
  ASSERT_EQ(cvode.table.rows.size(), 1001u);
  ASSERT_EQ(simbody.table.rows.size(), 1001u);
  const double dq = max_difference(cvode.table, simbody.table, "q_");
  const double dqd = max_difference(cvode.table, simbody.table, "qd_");
  std::printf("max |q_cvode - q_simbody| = %.3e rad, max |qd_cvode - qd_simbody| = %.3e rad/s over 1 s\n", dq, dqd);
  EXPECT_LE(dq, 1e-7);
  EXPECT_LE(dqd, 2e-7);
  // The arm does move: the stroke is 0.2 m along y.
  EXPECT_GT(max_of(cvode.table, "qd_1"), 0.05);
  EXPECT_GE(min_of(cvode.table, "plant_balance"), -1e-9);
  EXPECT_GT(cvode.table.column("plant_balance").back(), 0.0);
  EXPECT_GE(min_of(cvode.table, "controller_balance"), -1e-9);
}

// From a moving state: the CVODE plant starts at p = M(q) qd0 (M(q)^-1
// read from the model), so its first row is qd0 and its kinetic energy
// Simbody's, and the runs agree as from rest.
TEST(PandaClosedLoop, CvodePlantStartsFromAMovingState) {
  const std::string qd0 = "qd0 = [0.2, -0.1, 0, 0.3, 0, 0, 0.1]\n";
  const RunOutcome cvode = run_file(variant_of_panda_cvode("panda_cvode_moving", "cvode", qd0), "panda_cvode_moving",
                                    "--duration 0.2 --no-plots");
  ASSERT_EQ(cvode.status, 0) << cvode.out;
  const RunOutcome simbody = run_file(variant_of_panda_cvode("panda_simbody_moving", "simbody", qd0),
                                      "panda_simbody_moving", "--duration 0.2 --no-plots");
  ASSERT_EQ(simbody.status, 0) << simbody.out;
  ASSERT_FALSE(cvode.table.rows.empty());
  const double expected[] = {0.2, -0.1, 0.0, 0.3, 0.0, 0.0, 0.1};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(cvode.table.column("qd_" + std::to_string(i + 1)).front(), expected[i], 1e-12);
  EXPECT_NEAR(cvode.table.column("kinetic").front(), simbody.table.column("kinetic").front(), 1e-12);
  EXPECT_LE(max_difference(cvode.table, simbody.table, "q_"), 1e-7);
  EXPECT_LE(max_difference(cvode.table, simbody.table, "qd_"), 2e-7);
}

// The plant's bond graph is compiled once per user cache, like the
// controller.
TEST(PandaClosedLoop, ReusesTheCompiledCvodePlant) {
  const RunOutcome first = run_scenario("panda_cvode", "--duration 0.05 --no-plots");
  ASSERT_EQ(first.status, 0) << first.out;
  const RunOutcome second = run_scenario("panda_cvode", "--duration 0.05 --no-plots");
  ASSERT_EQ(second.status, 0) << second.out;
  EXPECT_EQ(second.out.find("compiling the CVODE plant"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("(plant from the cache)"), std::string::npos) << second.out;
  EXPECT_EQ(second.table.rows.size(), 51u);
}

}  // namespace
