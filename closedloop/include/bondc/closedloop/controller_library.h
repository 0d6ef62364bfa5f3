#pragma once
/// @file
/// A scenario's controller, compiled: the compiler runs on the model
/// (through the equations), generates the controller class and its C
/// interface (codegen/controller_abi_wrapper.h), compiles both into a
/// shared object through the per-user cache (driver/shared_object.h) and
/// loads it. The scenario's parameter overrides are checked here against
/// the model's parameters: name, unit and declared range (the passivity
/// verdict assumes the range).

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bondc/closedloop/scenario.h"
#include "bondc/control/controller_abi.h"
#include "bondc/control/controller_abi_export.h"
#include "driver/pipeline.h"
#include "driver/shared_object.h"

namespace bondc::closedloop {

/// Controllers linked into the program (bondc/control/controller_abi_export.h),
/// each used for a model only while the front end still generates the code
/// compiled in.
using ControllerRegistry = std::vector<const control::RegisteredController*>;

/// The controller model, compiled to C++ (not yet to machine code): what
/// the scenario is checked against before the C++ compiler runs.
struct ControllerModel {
  std::string model;                       ///< the model's name
  std::string passivity;                   ///< the verdict, e.g. "passive-with-guard"
  std::filesystem::path urdf;              ///< the model's robot's URDF
  int dof = 0;
  std::vector<std::string> links;          ///< the robot's URDF links
  std::vector<std::string> telemetry;      ///< the Telemetry's fields
  std::vector<double> params;              ///< the defaults with the scenario's overrides
  /// The generated files (the class, its source, the robot's and the
  /// kernels' shared files) and the C interface, named as written.
  std::vector<std::pair<std::string, std::string>> files;
  /// The registry's entry for this code (then nothing is compiled), or null.
  const control::RegisteredController* registered = nullptr;
  /// The parameters given as a link's coordinate at q0 (index into params).
  std::vector<std::pair<std::size_t, Scenario::Param::Start>> start_params;
};

/// Runs the compiler on `scenario.controller` through passivity and
/// generates its C++. A registry entry of the same model whose code hash equals
/// that of what `bondc generate` writes for the model now replaces the
/// compilation. The model's diagnostics go to `model` (its own source
/// manager); the scenario's (unknown parameter, wrong unit, out of range,
/// no controller) to `diags`. Nullopt on any error.
std::optional<ControllerModel> prepare_controller(const Scenario& scenario, Compilation& model,
                                                  DiagnosticEngine& diags, const ControllerRegistry* registry);

/// The controller compiled and loaded. Not real-time: create() allocates.
/// Copies share the loaded object (a campaign's runs of one model).
struct ControllerLibrary {
  std::shared_ptr<SharedLibrary> library;
  const bondc_controller_abi* abi = nullptr;
};

/// The registered controller, or: compiles the generated C++ into a shared
/// object through the per-user cache and loads it; `on_compile` is called before the C++ compiler runs.
/// Nullopt with `error` set on failure.
std::optional<ControllerLibrary> load_controller(const ControllerModel& model, bool no_cache,
                                                 const std::function<void()>& on_compile, std::string& error);

}  // namespace bondc::closedloop
