#pragma once
/// @file
/// Everything between a scenario file and the first control cycle: load and
/// check the scenario, compile the controller (or take it from the cache),
/// check it against the plant's URDF, build the plant: Simbody's with the
/// joint physics and environment, or the robot's bond graph on CVODE
/// (compiled, or taken from the cache, like the controller). `bondc run`
/// and bench/closedloop share it.

#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bondc/closedloop/controller_library.h"
#include "bondc/closedloop/engine.h"
#include "bondc/closedloop/plant.h"
#include "bondc/closedloop/scenario.h"
#include "bondc/closedloop/scenario_loader.h"
#include "bondc/validation/simbody_plant.h"

namespace bondc::closedloop {

/// Command-line settings that override the file's.
struct RunOverrides {
  std::string out_dir;
  double duration = -1.0;  ///< s; <= 0: the file's
  bool no_cache = false, no_plots = false;
  /// Controllers linked into the program (the in-tree ones); null: none.
  const ControllerRegistry* registry = nullptr;
};

/// A run ready to start. Not copyable (the plants own Simbody systems).
struct PreparedRun {
  Scenario scenario;
  ControllerModel model;
  ControllerLibrary controller;
  bool compiled = false;  ///< the C++ compiler ran (a cache miss)
  bool plant_compiled = false;  ///< engine = "cvode": the plant model's C++ compiler ran
  Eigen::VectorXd q0, qd0;
  /// The robot alone (gravity the controller compensates; kinematics for
  /// the environment) and the simulated plant: with engine = "simbody" the
  /// Simbody plant `simbody` behind the loop's interface, else the CVODE
  /// plant (and `simbody` is null).
  std::shared_ptr<const validation::SimbodyPlant> robot;
  std::unique_ptr<validation::SimbodyPlant> simbody;
  std::unique_ptr<Plant> plant;
  LoopSetup setup;
};

/// The controllers a process has compiled and loaded, by what they were
/// made from (model file, top model, parameter overrides): the runs of a
/// campaign that share a controller run the compiler once.
using ControllerMemo = std::map<std::string, std::pair<ControllerModel, ControllerLibrary>>;

/// What a campaign changes in a scenario (campaign/): values put in place
/// of the file's, whose origin is a file of `sources`, and the memo of
/// loaded controllers.
struct ScenarioVariation {
  SourceManager* sources = nullptr;
  std::vector<ScenarioPatch> patches;
  ControllerMemo* controllers = nullptr;
};

/// Prepares the scenario at `path` (with `variation`'s values, if any): one
/// run, or one per [[run]] of the file (an experiment), in the file's
/// order, every one checked and compiled before any runs. Diagnostics and
/// errors go to `err` (clang-style), as does the note that a controller is
/// being compiled. `edit`, when given, may change each run's scenario first
/// (bondc experiment's options). Nullopt on any error.
std::optional<std::vector<PreparedRun>> prepare_runs(const std::string& path, const RunOverrides& overrides,
                                                     std::ostream& err,
                                                     const std::function<void(Scenario&)>& edit = {},
                                                     const ScenarioVariation* variation = nullptr);

/// prepare_runs() of a file with a single run.
std::optional<PreparedRun> prepare_run(const std::string& path, const RunOverrides& overrides, std::ostream& err,
                                       const ScenarioVariation* variation = nullptr);

/// Creates the controller, resets the plant to (q0, qd0) at t = 0 and runs
/// the loop; the run can be executed again.
LoopResult execute(PreparedRun& run);

/// What `bondc run` does with a prepared run: says what runs, executes it
/// with progress on `err`, writes the output folder (report.h), prints the
/// criteria; the exit status (0 all criteria hold, 1 otherwise or when the
/// plant failed or the output cannot be written).
int execute_and_report(PreparedRun& run, std::ostream& out, std::ostream& err);

}  // namespace bondc::closedloop
