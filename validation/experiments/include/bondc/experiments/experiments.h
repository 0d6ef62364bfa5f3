#pragma once
/// @file
/// The closed-loop experiments of the dissertation's chapters 3 and 4 on the
/// Simbody iiwa 14: ch3-line (sec. 3.5.1), ch3-circle (sec. 3.5.2),
/// ch4-collision (sec. 4.2.1 and 4.3.4). Each is a scenario file with one
/// run per controller (models/scenarios/ch3_line.toml, ch3_circle.toml,
/// ch4_collision.toml) on the closed-loop engine of `bondc run`, the
/// in-tree controllers taken from the registry (in_tree_controllers.h);
/// what is written per controller is the engine's log (closedloop/engine.h),
/// plus manifest.csv, summary.md with the experiment's tables and the plots.

#include <functional>
#include <string>
#include <vector>

#include "bondc/experiments/table.h"

namespace bondc::experiments {

/// Options of run_experiment().
struct ExperimentOptions {
  /// Output folder (created).
  std::string out_dir = "out/experiments";
  /// Simulated time, s; 0 for the experiment's own length.
  double duration = 0.0;
  /// ch4-collision: the device's spring, "arm" (25 N/mm) or "hand" (75 N/mm).
  std::string device = "arm";
  /// Keep the scenario's reflected rotor inertias ([plant] armature, the
  /// kAssumedReflectedInertia of iiwa14_model.h); false: none.
  bool rotors = true;
  /// The folder of the scenario files; empty: <bin>/../share/bondc/models/scenarios
  /// (support/install_layout.h: installed there, the source tree's
  /// models/scenarios in the build tree).
  std::string scenario_dir;
  /// Draw the plots (python3 with matplotlib) after writing the CSVs.
  bool plots = true;
  /// Progress lines on stderr, about once per simulated second.
  std::function<void(const std::string&)> progress;
};

/// One controller's run.
struct ControllerRun {
  /// File stem, e.g. "superposition".
  std::string name;
  /// Label in plots and tables, e.g. "superposition (hand-written stand-in)".
  std::string label;
  /// The logged loop.
  Table table;
  /// Wall time of the simulation, s (not written to any file).
  double wall_seconds = 0.0;
};

/// An experiment's outcome.
struct ExperimentResult {
  /// "ch3-line", "ch3-circle" or "ch4-collision".
  std::string name;
  /// Simulated time, s.
  double duration = 0.0;
  /// One run per controller.
  std::vector<ControllerRun> runs;
  /// The markdown summary (what summary.md holds).
  std::string summary;
  /// A short text for the terminal (the RMSE or force table).
  std::string console;
  /// Empty, or what went wrong.
  std::string error;
};

/// Names of the experiments.
[[nodiscard]] std::vector<std::string> experiment_names();

/// Runs experiment `name` (simulation only; nothing is written).
[[nodiscard]] ExperimentResult run_experiment(const std::string& name,
                                              const ExperimentOptions& options);

/// Writes the CSVs, manifest.csv and summary.md to options.out_dir and, if
/// options.plots, draws the plots (scripts/plot_experiment.py). Returns an
/// empty string, or an error; a missing matplotlib is reported in `warning`.
[[nodiscard]] std::string write_experiment(const ExperimentResult& result,
                                           const ExperimentOptions& options, std::string& warning);

}  // namespace bondc::experiments
