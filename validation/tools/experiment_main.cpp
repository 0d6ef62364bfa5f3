// bondc-experiment: the closed-loop experiments of the dissertation's
// chapters 3 and 4 on the Simbody iiwa 14 (validation/experiments).
//
//   bondc-experiment [ch3-line|ch3-circle|ch4-collision] [--out DIR]
//       [--duration S] [--device arm|hand] [--no-rotors] [--no-plots] [--quiet]
//
// Each experiment is a scenario file of <bin>/../share/bondc/models/scenarios
// (in the build tree: the source tree's models/scenarios), so it runs from
// any directory.

#include <cstdlib>
#include <iostream>
#include <string>

#include "bondc/experiments/experiments.h"

namespace {

constexpr const char* kUsage =
    "usage: bondc-experiment [ch3-line|ch3-circle|ch4-collision] [--out DIR] [--duration S]\n"
    "       [--device arm|hand] [--no-rotors] [--no-plots] [--quiet]\n"
    "\n"
    "Runs an experiment of the dissertation on the Simbody iiwa 14 (default ch3-line) and\n"
    "writes CSV per controller, manifest.csv, summary.md and PNG plots to DIR\n"
    "(default out/experiments/NAME). --duration shortens (or lengthens) the simulated time;\n"
    "--device picks ch4-collision's spring (arm 25 N/mm, hand 75 N/mm); --no-rotors\n"
    "simulates the URDF's rigid bodies only, without the assumed reflected rotor inertias.\n"
    "Each experiment is a scenario file (models/scenarios/ch3_line.toml, ch3_circle.toml,\n"
    "ch4_collision.toml; installed in share/bondc/models/scenarios) run by the engine of\n"
    "bondc run.\n"
    "\n"
    "exit status: 0 success, 1 failure, 2 wrong usage\n";

int usage_error(const std::string& message) {
  std::cerr << "bondc-experiment: error: " << message << "\n" << kUsage;
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  namespace ex = bondc::experiments;
  std::string name;
  std::string out;
  ex::ExperimentOptions options;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--out" || arg == "--duration" || arg == "--device") {
      if (!has_value) {
        return usage_error(arg + " needs a value");
      }
      const std::string value = argv[++i];
      if (arg == "--out") {
        out = value;
      } else if (arg == "--device") {
        options.device = value;
      } else {
        char* end = nullptr;
        options.duration = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !(options.duration > 0.0)) {
          return usage_error("--duration expects a positive number of seconds, got '" + value + "'");
        }
      }
    } else if (arg == "--no-rotors") {
      options.rotors = false;
    } else if (arg == "--no-plots") {
      options.plots = false;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (name.empty() && !arg.empty() && arg[0] != '-') {
      name = arg;
    } else {
      return usage_error("unexpected argument '" + arg + "'");
    }
  }
  if (name.empty()) {
    name = "ch3-line";
  }
  bool known = false;
  for (const std::string& n : ex::experiment_names()) {
    known = known || n == name;
  }
  if (!known) {
    return usage_error("unknown experiment '" + name + "' (ch3-line, ch3-circle or ch4-collision)");
  }
  if (options.device != "arm" && options.device != "hand") {
    return usage_error("--device must be arm or hand, got '" + options.device + "'");
  }
  options.out_dir = out.empty() ? "out/experiments/" + name : out;
  if (!quiet) {
    options.progress = [](const std::string& line) { std::cerr << line << "\n"; };
  }
  const ex::ExperimentResult result = ex::run_experiment(name, options);
  if (!result.error.empty()) {
    std::cerr << "bondc-experiment: error: " << result.error << "\n";
    return 1;
  }
  std::string warning;
  if (const std::string err = ex::write_experiment(result, options, warning); !err.empty()) {
    std::cerr << "bondc-experiment: error: " << err << "\n";
    return 1;
  }
  if (!warning.empty()) {
    std::cerr << "bondc-experiment: warning: " << warning << "\n";
  }
  std::cout << result.name << ": " << result.duration << " s simulated\n" << result.console;
  for (const ex::ControllerRun& run : result.runs) {
    std::cout << "  " << run.label << ": " << run.wall_seconds << " s wall, real-time factor "
              << result.duration / run.wall_seconds << "\n";
  }
  std::cout << "wrote " << options.out_dir << "/ (summary.md, manifest.csv, "
            << (options.plots && warning.empty() ? "CSV and plots" : "CSV") << ")\n";
  return 0;
}
