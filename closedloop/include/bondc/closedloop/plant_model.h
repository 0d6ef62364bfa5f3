#pragma once
/// @file
/// The robot's own bond graph as the plant of engine = "cvode": written
/// from the scenario as a model of the language,
///
///   model plant {
///     param friction_1: N*m*s = 0 in [0, inf];  ...  (N*s/m for a prismatic joint)
///     input tau_1: N*m;  ...                          (N for a prismatic joint)
///     robot arm = urdf("/abs/robot.urdf") { gravity = [...]; damping = 0 or 1; }
///     Se drive[n] { e = [tau_1, ..., tau_n]; }
///     R friction[n] { e = [friction_1 * f[0], ..., friction_n * f[n-1]]; }
///     bond drive -> arm;
///     bond arm -> friction;
///   }
///
/// run through the front end and the model code generation as `bondc
/// simulate` does, compiled into a shared object through the per-user
/// cache (driver/shared_object.h) and loaded. The viscous friction is a
/// parameter (set when the plant is made, cvode_plant.h), the initial state
/// is the loop's: the compiled model depends on the URDF, the gravity and
/// `urdf_damping` only, so scenarios that differ in anything else share it.

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "bondc/robot/robot_model.h"
#include "bondc/sim/model_abi.h"
#include "driver/shared_object.h"

namespace bondc::closedloop {

/// What the plant's bond graph is written from.
struct PlantModelSpec {
  std::filesystem::path urdf;  ///< absolute
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  bool urdf_damping = false;   ///< the URDF's <dynamics damping> (the robot's damping = 1)
};

/// The names the bond graph gives its parts (cvode_plant.cpp finds its
/// states, inputs, parameters and ports by them).
inline constexpr const char* kPlantRobot = "arm";
inline constexpr const char* kPlantDrive = "drive";
inline constexpr const char* kPlantFrictionParam = "friction_";

/// The model text for `robot` (loaded from spec.urdf).
std::string plant_bond_graph(const PlantModelSpec& spec, const robot::RobotModel& robot);

/// The compiled plant model. Copies share the loaded object.
struct PlantModel {
  std::shared_ptr<SharedLibrary> library;
  const bondc_model_abi* abi = nullptr;
  bool compiled = false;  ///< the C++ compiler ran (a cache miss)
};

/// Writes, generates, compiles (or finds in the cache) and loads the plant
/// model; `on_compile` is called before the C++ compiler runs. Nullopt with
/// `error` set on failure.
std::optional<PlantModel> load_plant_model(const PlantModelSpec& spec, bool no_cache,
                                           const std::function<void()>& on_compile, std::string& error);

}  // namespace bondc::closedloop
