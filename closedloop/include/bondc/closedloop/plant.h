#pragma once
/// @file
/// The simulated plant as the closed loop (engine.h) drives it: a joint
/// state advanced in time under held joint torques (zero-order hold), its
/// energies, and the brakes of the collision stop. Two engines implement it
/// ([plant] engine, docs/scenarios.md): SimbodyLoopPlant (the URDF's
/// multibody model with the scenario's joint physics and environment) and
/// CvodePlant (the robot's own bond graph on CVODE).

#include <Eigen/Core>

namespace bondc::closedloop {

class Plant {
 public:
  virtual ~Plant() = default;
  Plant() = default;
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// Sets time to `t` and the joint state; clears the held torques and
  /// releases the brakes.
  virtual void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) = 0;
  /// Holds `tau` (N m or N per joint) from now on.
  virtual void set_joint_torques(const Eigen::VectorXd& tau) = 0;
  /// Integrates to time `t` (>= time()) with the held torques; throws
  /// std::exception (with the integrator's reason) on failure.
  virtual void advance_to(double t) = 0;
  [[nodiscard]] virtual double time() const = 0;
  /// Joint positions (rad or m) and velocities (rad/s or m/s).
  [[nodiscard]] virtual Eigen::VectorXd q() const = 0;
  [[nodiscard]] virtual Eigen::VectorXd qd() const = 0;
  /// Kinetic and gravitational potential energy of the current state, J.
  [[nodiscard]] virtual double current_kinetic_energy() const = 0;
  [[nodiscard]] virtual double current_potential_energy() const = 0;

  /// The brakes of the collision stop (validation::SimbodyPlant's
  /// engage_brakes()). An engine without brakes is never asked to engage
  /// them: the scenario loader refuses brakes for it.
  virtual void engage_brakes(const Eigen::VectorXd& holding_torque, double slip_velocity) = 0;
  /// Joints the brakes hold fixed.
  [[nodiscard]] virtual int locked_joints() const = 0;
  /// Kinetic energy the brakes' locks removed so far, J.
  [[nodiscard]] virtual double brake_lock_energy() const = 0;
};

}  // namespace bondc::closedloop
