#pragma once
/// @file
/// A closed-loop scenario: which controller model runs on which plant, at
/// which period, in which environment, what is written and what must hold.
/// Read from a TOML file (scenario_loader.h; the keys are listed in
/// docs/scenarios.md). Every value keeps the place it was written, so that
/// checks that need the compiled controller (joint count, link and column
/// names) still point into the file.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bondc/experiments/collision_device.h"
#include "support/source_manager.h"
#include "support/units.h"

namespace bondc::closedloop {

/// A value and where the file wrote it.
template <class T>
struct Located {
  T value{};
  SourceRange where;
};

/// Per-joint numbers: one number for every joint, or one per joint.
struct JointValues {
  std::vector<double> values;  ///< size 1 (every joint) or the joint count
  SourceRange where;
  /// The value for each of `dof` joints; false when the count differs.
  bool expand(int dof, Eigen::VectorXd& out) const;
};

/// A wrench applied to a link between `start` and `end`, switched on and
/// off by C^1 ramps of length `ramp` (smooth for the integrator).
struct WrenchLoad {
  Located<std::string> link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< point of application, link frame, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< world axes, N
  Eigen::Vector3d moment = Eigen::Vector3d::Zero(); ///< world axes, N m
  double start = 0.0, end = 1e300, ramp = 0.01;     ///< s
};

/// A frictionless plane (wall, table): a point on a link is pushed back
/// along `normal` with k d + c d' (never pulling) while it is a depth d
/// past the plane.
struct PlaneContact {
  Located<std::string> link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< contact point, link frame, m
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< a point of the plane, world, m
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< unit, pointing out of the obstacle
  double stiffness = 1e5;                             ///< N/m
  double damping = 0.0;                               ///< N s/m
};

/// The measuring device of chapter 4 (experiments/collision_device.h).
struct Device {
  Located<std::string> link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< contact point, link frame, m
  experiments::CollisionDeviceParams params;
  /// When set, the surface point is the contact point's position at q0
  /// plus this offset (world axes, m) instead of params.surface_point.
  std::optional<Eigen::Vector3d> surface_offset;
};

/// The classical collision reaction (engine.h's CollisionStop) as written.
struct CollisionStopSpec {
  double observer_gain = 100.0;  ///< 1/s
  double threshold = 20.0;       ///< N m
  bool brakes = true;
  std::optional<JointValues> brake_torque;  ///< default: the URDF's effort limits
  double slip_velocity = 0.01;   ///< rad/s
};

/// A rigid payload welded to a link.
struct Payload {
  Located<std::string> link;
  double mass = 0.0;                                   ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();       ///< centre of mass, link frame, m
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();   ///< principal moments about the com, kg m^2
};

/// A pass/fail criterion on one logged column: `statistic` of the column
/// over the run (after `after` seconds) must lie within the bounds.
struct Criterion {
  enum class Statistic { kMax, kMin, kMaxAbs, kFinal, kRms };
  Located<std::string> column;
  Statistic statistic = Statistic::kMax;
  std::optional<double> at_most, at_least;
  double after = 0.0;  ///< s: ignore the samples before (a settling time)
  SourceRange where;   ///< the criterion's table
};

/// The statistics by their names in a scenario file, in one table for the
/// loader and the report.
inline constexpr std::pair<std::string_view, Criterion::Statistic> kStatistics[] = {
    {"max", Criterion::Statistic::kMax},       {"min", Criterion::Statistic::kMin},
    {"max_abs", Criterion::Statistic::kMaxAbs}, {"final", Criterion::Statistic::kFinal},
    {"rms", Criterion::Statistic::kRms}};

/// What simulates the plant ([plant] engine): Simbody from the URDF (the
/// independent reference, with the joint physics and the environment), or
/// CVODE on the robot's own bond graph (cvode_plant.h: joint torques,
/// gravity and viscous joint friction only).
enum class PlantEngine { kSimbody, kCvode };

struct Scenario {
  std::filesystem::path file;  ///< the scenario file itself
  std::string name;            ///< `name`, else the file's stem
  std::string description;
  std::string label;           ///< in tables and plots; default: the name

  // [controller]
  Located<std::filesystem::path> controller;  ///< the controller model (.bg), resolved
  std::string top;                            ///< model to take from the file (empty: the last)
  /// A parameter override: SI, or a quantity whose unit is checked against
  /// the model's once it is compiled, or (`start`) a coordinate of a link's
  /// origin at the scenario's q0, in m.
  struct Param {
    Located<std::string> name;
    double value = 0.0;
    std::optional<Unit> unit;
    SourceRange value_where;
    struct Start {
      Located<std::string> link;
      int axis = 0;  ///< 0, 1, 2: world x, y, z
    };
    std::optional<Start> start;
  };
  std::vector<Param> params;

  // [plant]
  Located<PlantEngine> engine;      ///< where: the key, when written
  std::optional<Located<std::filesystem::path>> urdf;  ///< default: the controller's robot's
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  bool urdf_damping = false;        ///< the URDF's <dynamics damping>
  std::optional<JointValues> armature;         ///< reflected rotor inertia, kg m^2
  std::optional<JointValues> viscous_friction; ///< N m s/rad
  std::optional<JointValues> coulomb_friction; ///< N m
  double friction_velocity = 0.01;  ///< rad/s: regularises Coulomb friction (tanh)
  bool joint_limits = true;         ///< stiff stops at the URDF's position limits
  double limit_stiffness = 1e4;     ///< N m/rad
  double limit_damping = 10.0;      ///< N m s/rad
  bool torque_limits = true;        ///< the drives saturate at the URDF's effort limits
  double accuracy = 1e-8;           ///< the integrator's relative accuracy

  // [control]
  double period = 0.001;            ///< s (zero-order hold)
  double duration = 1.0;            ///< s
  std::optional<JointValues> q0;    ///< default: the controller's q0
  std::optional<JointValues> qd0;   ///< default: at rest
  double noise_q = 0.0, noise_qd = 0.0;  ///< std. deviation of measurement noise
  unsigned noise_seed = 1;

  // [[wrench]], [[plane]], [[device]], [[payload]]
  std::vector<WrenchLoad> wrenches;
  std::vector<PlaneContact> planes;
  std::vector<Device> devices;
  std::vector<Payload> payloads;

  // [collision_stop]
  std::optional<CollisionStopSpec> collision_stop;

  // [output]
  std::filesystem::path out_dir;  ///< default: <name>-run in the working directory
  bool plots = true;

  // [[criterion]]
  std::vector<Criterion> criteria;

  /// [[run]]: an experiment's runs, each this scenario with its own name,
  /// label and [controller] (and no runs), its parameters after the file's
  /// [controller.params] (which all runs share); out_dir is this out_dir/name.
  std::vector<Scenario> runs;
};

}  // namespace bondc::closedloop
