// The dissertation's experiments at full length, from their scenario files,
// give the tables docs/experiments.md shows, to its digits (issue 17); and
// bondc experiment's registry of in-tree controllers is used for a model
// only while the model generates the code compiled in.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bondc/closedloop/controller_library.h"
#include "bondc/experiments/experiments.h"
#include "bondc/experiments/in_tree_controllers.h"

namespace bondc::test {
namespace {

namespace ex = bondc::experiments;
namespace fs = std::filesystem;

// A full run (the file's duration) of experiment `name`, no plots, on the
// source tree's scenario files (the tests run in its root).
ex::ExperimentResult full_run(const char* name, const char* device = "arm") {
  ex::ExperimentOptions options;
  options.plots = false;
  options.device = device;
  options.scenario_dir = "models/scenarios";
  return ex::run_experiment(name, options);
}

// The lines of `text` from the one starting with `first` to the one
// starting with `last`, both included.
std::string lines_between(const std::string& text, const std::string& first, const std::string& last) {
  const std::size_t b = text.find("\n" + first);
  const std::size_t e = text.find("\n" + last, b);
  if (b == std::string::npos || e == std::string::npos) return {};
  return text.substr(b + 1, text.find('\n', e + 1) - b);
}

// Experiment `name` runs `duration` s and prints the RMSE table `table`.
void expect_rmse_table(const char* name, double duration, const std::string& table) {
  const ex::ExperimentResult r = full_run(name);
  ASSERT_TRUE(r.error.empty()) << r.error;
  EXPECT_EQ(r.duration, duration);
  EXPECT_EQ(r.console, table);
}

// docs/experiments.md, ch3-line: the RMSE of the four controllers.
TEST(ExperimentTables, Ch3LineGivesTheDocumentedRmse) {
  expect_rmse_table("ch3-line", 19.0,
                    "RMSE (eq. 3.53) | main task (flange) | elbow\n"
                    "  superposition (generated from models/bondgraphs/controllers/ch3_line_superposition.bg)"
                    " | 17.77 mm | 41.67 mm\n"
                    "  nullspace projection (generated from models/bondgraphs/controllers/ch3_line_nullspace.bg)"
                    " | 7.67 mm | 58.75 mm\n"
                    "  impedance shaping (generated from models/bondgraphs/controllers/ch3_line_shaping.bg)"
                    " | 8.72 mm | 70.34 mm\n"
                    "  nullspace projection, decoupled (generated from"
                    " models/bondgraphs/controllers/ch3_line_nullspace_decoupled.bg) | 12.97 mm | 52.66 mm\n");
}

// docs/experiments.md, ch3-circle: the RMSE of the five controllers.
TEST(ExperimentTables, Ch3CircleGivesTheDocumentedRmse) {
  expect_rmse_table("ch3-circle", 21.0,
                    "RMSE (eq. 3.53) | main task (flange) | elbow | orientation\n"
                    "  superposition (generated from models/bondgraphs/controllers/ch3_circle_superposition.bg)"
                    " | 8.21 mm | 14.76 mm | 0.0246 rad\n"
                    "  nullspace projection (generated from models/bondgraphs/controllers/ch3_circle_nullspace.bg)"
                    " | 104.65 mm | 33.31 mm | 0.6051 rad\n"
                    "  impedance shaping (generated from models/bondgraphs/controllers/ch3_circle_shaping.bg)"
                    " | 2.27 mm | 1.09 mm | 0.2096 rad\n"
                    "  impedance shaping without the passivity check (generated from"
                    " models/bondgraphs/controllers/ch3_circle_shaping_unchecked.bg)"
                    " | 2.27 mm | 1.09 mm | 0.2096 rad\n"
                    "  nullspace projection, decoupled (generated from"
                    " models/bondgraphs/controllers/ch3_circle_nullspace_decoupled.bg)"
                    " | 2.66 mm | 0.12 mm | 0.3388 rad\n");
}

// docs/experiments.md, ch4-collision with either spring: contact speed,
// peak and quasi-static forces, the stop 40 ms (arm) or 30 ms (hand) after
// the first contact, L_c.
TEST(ExperimentTables, Ch4CollisionGivesTheDocumentedForces) {
  // device; peak and quasi-static force, classical | budget; stop time.
  const char* const cases[][4] = {{"arm", "127.30 | 97.44", "127.17 | 31.60", "2.140"},
                                  {"hand", "178.68 | 126.78", "178.06 | 24.43", "2.130"}};
  for (const auto& [device, peak, quasi_static, stop] : cases) {
    const ex::ExperimentResult r = full_run("ch4-collision", device);
    ASSERT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(lines_between(r.summary, "| first contact (s)", "| max L_c while the controller drives (J)"),
              std::string("| first contact (s) | 2.100 | 2.355 |\n"
                          "| flange speed at contact v_col (m/s) | 0.268 | 0.174 |\n"
                          "| peak (transient) force (N) | ") +
                  peak + " |\n| quasi-static force, 0.5 s after first contact (N) | " + quasi_static +
                  " |\n| stop triggered (s) | " + stop +
                  " | - |\n"
                  "| max L_c while the controller drives (J) | 1.293 | 0.520 |\n")
        << device;
  }
}

// ---------------------------------------------------------------------------
// The registry.

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// What the runner makes of controller model `model` (no C++ compiled).
std::optional<closedloop::ControllerModel> prepare(const fs::path& model) {
  closedloop::Scenario s;
  s.controller.value = model;
  Compilation c;
  SourceManager sources;
  DiagnosticEngine diags(sources);
  return closedloop::prepare_controller(s, c, diags, &ex::in_tree_controllers());
}

// A copy of models/bondgraphs/controllers/ch3_line_superposition.bg in a
// folder of its own, its URDF named by absolute path, `from` replaced by
// `to` in its text.
fs::path copied_model(const std::string& folder, const std::string& from, const std::string& to) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_registry_test_" + folder);
  fs::create_directories(dir);
  std::string text = slurp("models/bondgraphs/controllers/ch3_line_superposition.bg");
  const std::string urdf = "\"../../robots/iiwa14.urdf\"";
  const std::size_t at = text.find(urdf);
  if (at != std::string::npos)
    text.replace(at, urdf.size(), "\"" + fs::absolute("models/robots/iiwa14.urdf").string() + "\"");
  if (const std::size_t p = text.find(from); p != std::string::npos) text.replace(p, from.size(), to);
  const fs::path out = dir / "ch3_line_superposition.bg";
  std::ofstream(out, std::ios::binary) << text;
  return out;
}

// The in-tree model, and the same model elsewhere (another folder, its
// URDF by absolute path, a comment added), generate the code compiled in:
// both use the entry, and nothing is left to compile.
TEST(ControllerRegistry, TheSameCodeWhereverTheModelIsUsesTheEntry) {
  const auto in_tree = prepare("models/bondgraphs/controllers/ch3_line_superposition.bg");
  ASSERT_TRUE(in_tree);
  ASSERT_NE(in_tree->registered, nullptr);
  EXPECT_STREQ(in_tree->registered->model, "Ch3LineSuperposition");
  EXPECT_TRUE(in_tree->files.empty());
  const fs::path copy =
      copied_model("moved", "model Ch3LineSuperposition {", "// a copy\nmodel Ch3LineSuperposition {");
  const auto moved = prepare(copy);
  fs::remove_all(copy.parent_path());
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->registered, in_tree->registered);
}

// A changed model (a default gain) generates other code: the entry of its
// name is stale, and the runner compiles the model as bondc run does.
TEST(ControllerRegistry, AChangedModelDoesNotUseTheStaleEntry) {
  const std::string gain = "param k_flange: N/m = 1500 in [0, inf];";
  ASSERT_NE(slurp("models/bondgraphs/controllers/ch3_line_superposition.bg").find(gain), std::string::npos);
  const fs::path copy = copied_model("changed", gain, "param k_flange: N/m = 1400 in [0, inf];");
  const auto changed = prepare(copy);
  fs::remove_all(copy.parent_path());
  ASSERT_TRUE(changed);
  EXPECT_EQ(changed->model, "Ch3LineSuperposition");
  EXPECT_EQ(changed->registered, nullptr);
  EXPECT_FALSE(changed->files.empty());
  EXPECT_EQ(changed->params.front(), 1400.0);
}

}  // namespace
}  // namespace bondc::test
