#pragma once
/// @file
/// The closed loop of `bondc run`: a controller behind the C interface of
/// bondc/control/controller_abi.h on a simulated plant (plant.h: Simbody
/// from the URDF, or the robot's bond graph on CVODE), sampled every
/// `period` with zero-order hold, as on a robot's torque interface.
///
/// Per cycle k (t_k = k T): read the plant's (q, qd), add the measurement
/// noise, call step(), saturate the command at the torque limits (the
/// drives), log, hold the torque and integrate to t_{k+1}.
///
/// Columns (joints numbered from 1, as bondc experiment's): t; q_i, qd_i,
/// tau_i (the torque held from t on, after saturation); saturated (1 when
/// the drives clipped the command); kinetic, potential (plant, J);
/// robot_kinetic (J, 1/2 qd^T M(q) qd of the robot alone at the measured
/// state: the kinetic energy a controller's model of the robot sees, no
/// rotors or payload);
/// environment_energy (J, stored by planes, devices, joint stops);
/// contact_force (N, sum over the contact elements); plant_work (J, of
/// the held torques, exact under zero-order hold); external_work (J, of
/// the prescribed wrenches, trapezoidal); plant_balance (J: plant_work +
/// external_work minus the change of kinetic + potential +
/// environment_energy, the energy friction, stops and contact damping
/// dissipated: >= 0 up to the integrator's error); controller_received
/// (J: sum over past cycles of -(tau - g(q))^T dq, the energy the
/// controller received from the robot, its gravity compensation
/// excluded, g from the robot alone); the telemetry as tm_<name>; and,
/// when the telemetry has `storage`, controller_balance = received plus
/// the integral of tm_reference_power (when present) minus the change of
/// the storage: >= 0 for a passive controller.
///
/// With a collision stop (the classical reaction of sec. 4.2.1) the loop
/// also runs a momentum observer on the measured state and the held torque
/// (control/momentum_observer.h; M(q) + diag(armature), C^T qd and g(q) of
/// the robot alone) and, once any joint's estimate exceeds the threshold,
/// switches the drives off (STOP 0: no torque from that cycle on, the
/// controller's port disconnected, so controller_received stops changing)
/// and engages the brakes. Its columns follow controller_received:
/// tau_ext_i (N m, the estimate), tau_ext_max (max_i |tau_ext_i|), stopped
/// (1 from the cycle the stop triggered), locked_joints, brake_lock_energy
/// (J, the kinetic energy locking the joints removed, which plant_balance
/// counts among the dissipated).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/closedloop/environment.h"
#include "bondc/closedloop/plant.h"
#include "bondc/control/controller_abi.h"
#include "bondc/experiments/table.h"
#include "bondc/validation/simbody_plant.h"

namespace bondc::closedloop {

/// The classical collision reaction: observer, threshold, brakes.
struct CollisionStop {
  double observer_gain = 100.0;  ///< K_O, 1/s (K_O T < 2)
  double threshold = 20.0;       ///< on max_i |tau_ext_i|, N m
  Eigen::VectorXd brake_torque;  ///< holding torque per joint, N m; empty: no brakes
  double slip_velocity = 0.01;   ///< of the brakes' regularised friction, rad/s
};

struct LoopSetup {
  double period = 0.001;    ///< s
  double duration = 1.0;    ///< s
  Eigen::VectorXd torque_limits;  ///< per joint, N m; empty: no saturation
  double noise_q = 0.0, noise_qd = 0.0;
  unsigned noise_seed = 1;
  std::vector<std::shared_ptr<const EnvironmentElement>> environment;
  std::optional<CollisionStop> collision_stop;
  /// The rotors' reflected inertia (the observer's M(q) + diag(armature));
  /// empty: none.
  Eigen::VectorXd armature;
  /// Called about every 1 % of the run with the time reached.
  std::function<void(double)> progress;
};

/// The logged run; `error` is set when the plant failed before the end (the
/// table then holds the cycles before the failure).
struct LoopResult {
  experiments::Table table;
  std::string error;
  long cycles = 0;
};

/// The log's column names for a controller with these telemetry fields,
/// with the collision stop's columns when `collision_stop`.
std::vector<std::string> loop_columns(int dof, const std::vector<std::string>& telemetry, bool collision_stop);

/// Runs `abi`'s instance `controller` on `plant` from its current state.
/// `robot` is a plant of the robot alone (no payload, no rotors): its
/// gravity torques are the ones the controller compensates.
LoopResult run_loop(Plant& plant, const validation::SimbodyPlant& robot,
                    const bondc_controller_abi& abi, void* controller, const LoopSetup& setup);

}  // namespace bondc::closedloop
