// bondc-run (`bondc run SCENARIO`): a controller model in closed loop on the
// Simbody plant of its URDF, as a scenario file says (closedloop/).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bondc/closedloop/report.h"
#include "bondc/closedloop/run_setup.h"

namespace {

namespace cl = bondc::closedloop;

constexpr int kOk = 0, kFailed = 1, kUsage = 2;

const char* const kHelp =
    "usage: bondc run SCENARIO.toml [--out DIR] [--duration S] [--no-cache] [--no-plots]\n"
    "\n"
    "Runs the scenario's controller model in closed loop on the Simbody plant\n"
    "of the model's URDF: compiles the controller (cached per user, like bondc\n"
    "simulate), samples it every period with zero-order hold, applies the\n"
    "scenario's environment (wrenches, planes, the chapter-4 device, payloads,\n"
    "joint friction and stops), and writes DIR/run.csv, DIR/summary.md and the\n"
    "plots (python3-matplotlib); a file of several runs ([[run]]) runs each into\n"
    "DIR/<name>/. The scenario's keys: docs/scenarios.md.\n"
    "\n"
    "  --out DIR      output folder (default: the scenario's [output] dir, else\n"
    "                 its name, in the current directory)\n"
    "  --duration S   simulated time instead of the scenario's\n"
    "  --no-cache     compile the controller anew\n"
    "  --no-plots     write no plots\n"
    "\n"
    "exit status: 0 every criterion holds, 1 a criterion failed, the run\n"
    "stopped early or the input has errors, 2 wrong usage\n";

int usage(const std::string& message) {
  std::cerr << "bondc run: error: " << message << "\nrun 'bondc run --help' for usage\n";
  return kUsage;
}

struct Args {
  std::string scenario, out;
  double duration = -1.0;
  bool no_cache = false, no_plots = false;
};

int parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "-h" || s == "--help") {
      std::cout << kHelp;
      std::exit(kOk);
    } else if (s == "--out" || s == "--duration") {
      if (i + 1 == argc) return usage(s + " takes a value");
      const std::string v = argv[++i];
      if (s == "--out") {
        a.out = v;
        continue;
      }
      char* end = nullptr;
      a.duration = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(a.duration) || !(a.duration > 0.0))
        return usage("--duration takes a positive number of seconds");
    } else if (s == "--no-cache") {
      a.no_cache = true;
    } else if (s == "--no-plots") {
      a.no_plots = true;
    } else if (!s.empty() && s[0] == '-') {
      return usage("unknown option '" + s + "'");
    } else if (a.scenario.empty()) {
      a.scenario = s;
    } else {
      return usage("expected one scenario file");
    }
  }
  return a.scenario.empty() ? usage("no scenario file") : kOk;
}

// Runs one prepared run, writes its files and reports its criteria; true
// when the run reached its end and every criterion holds.
bool run_one(cl::PreparedRun& run) {
  const cl::Scenario& s = run.scenario;
  const bondc_controller_abi& abi = *run.controller.abi;
  const int n = abi.dof;

  std::printf("%s: %s (%s) on %s, %d joints, %g s at %g ms%s\n", s.name.c_str(), run.model.model.c_str(),
              run.model.passivity.c_str(), abi.robot_name, n, s.duration, s.period * 1e3,
              run.compiled ? "" : " (controller from the cache)");
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  bool progress_shown = false;
  run.setup.progress = [&](double t) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start > std::chrono::seconds(2) && now - last > std::chrono::milliseconds(500)) {
      std::fprintf(stderr, "\rrun: t = %.3f / %g s (%3.0f%%)", t, s.duration, 100.0 * t / s.duration);
      last = now;
      progress_shown = true;
    }
  };
  const cl::LoopResult result = cl::execute(run);
  if (progress_shown) std::fprintf(stderr, "\n");

  cl::RunFacts facts;
  facts.controller = run.model.model;
  facts.robot = abi.robot_name;
  facts.dof = n;
  facts.passivity = run.model.passivity;
  facts.plant_error = result.error;
  facts.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  facts.simulated_seconds = result.table.rows.empty() ? 0.0 : result.table.rows.back().front();
  const std::vector<cl::CriterionResult> results = cl::evaluate_criteria(s, result.table);
  std::string warning;
  if (std::string err = cl::write_run(s, facts, result.table, results, warning); !err.empty()) {
    std::cerr << err << "\n";
    return false;
  }
  if (!warning.empty()) std::cerr << "bondc run: warning: no plots: " << warning << "\n";
  std::printf("simulated %g s in %.2f s wall (real-time factor %.1f); wrote %s/run.csv, summary.md%s\n",
              facts.simulated_seconds, facts.wall_seconds, facts.simulated_seconds / facts.wall_seconds,
              s.out_dir.string().c_str(), s.plots && warning.empty() ? " and plots" : "");
  bool pass = result.error.empty();
  if (!result.error.empty()) std::cerr << "bondc run: error: " << result.error << "\n";
  for (const cl::CriterionResult& r : results) {
    std::printf("  %s %s: %s\n", r.pass ? "pass" : "FAIL", r.text.c_str(),
                bondc::experiments::format_number(r.value).c_str());
    pass = pass && r.pass;
  }
  return pass;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (int rc = parse(argc, argv, args)) return rc;
  cl::RunOverrides overrides{args.out, args.duration, args.no_cache, args.no_plots, nullptr};
  std::optional<std::vector<cl::PreparedRun>> prepared = cl::prepare_runs(args.scenario, overrides, std::cerr);
  if (!prepared) return kFailed;
  bool pass = true;
  for (cl::PreparedRun& run : *prepared) pass = run_one(run) && pass;
  return pass ? kOk : kFailed;
}
