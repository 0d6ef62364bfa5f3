// bondc-run (`bondc run SCENARIO`): a controller model in closed loop on the
// Simbody plant of its URDF or the robot's own bond graph on CVODE, as a
// scenario file says (closedloop/).

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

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
    "DIR/<name>/. With [plant] engine = \"cvode\" the plant is the robot's own\n"
    "bond graph on CVODE instead (compiled and cached like the controller;\n"
    "joint torques, gravity and viscous friction only). The scenario's keys:\n"
    "docs/scenarios.md.\n"
    "\n"
    "  --out DIR      output folder (default: the scenario's [output] dir, else\n"
    "                 its name, in the current directory)\n"
    "  --duration S   simulated time instead of the scenario's\n"
    "  --no-cache     compile the controller (and the CVODE plant) anew\n"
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

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (int rc = parse(argc, argv, args)) return rc;
  cl::RunOverrides overrides{args.out, args.duration, args.no_cache, args.no_plots, nullptr};
  std::optional<std::vector<cl::PreparedRun>> prepared = cl::prepare_runs(args.scenario, overrides, std::cerr);
  if (!prepared) return kFailed;
  bool pass = true;
  for (cl::PreparedRun& run : *prepared) pass = cl::execute_and_report(run, std::cout, std::cerr) == kOk && pass;
  return pass ? kOk : kFailed;
}
