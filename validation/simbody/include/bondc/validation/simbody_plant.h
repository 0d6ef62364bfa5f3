#pragma once
/// @file
/// A Simbody 3.7 multibody model of a URDF robot, built independently of
/// bondc's RobotModel and generated code, as the reference for validation.
///
/// This header includes no Simbody header: Simbody's headers do not compile as
/// C++20, so only simbody_plant.cpp (compiled as C++17) sees them.
///
/// Conventions match the generated code: world = frame of the URDF root link,
/// joint coordinates in the URDF's depth-first joint order (joint_names()),
/// twists (v, w), wrenches (f, m). Simbody itself orders spatial vectors
/// (w, v); the conversion happens inside.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/spatial/se3.h"
#include "bondc/spatial/wrench.h"

namespace bondc::validation {

/// Loads on the robot produced by an external force element at one instant.
struct ExternalLoads {
  /// A wrench on a link: force (N) and moment (N m) in world axes, the moment
  /// taken about the link frame's origin.
  struct LinkWrench {
    /// URDF link name.
    std::string link;
    /// The wrench (f, m), world axes, moment about the link origin.
    spatial::Wrench world_F;
  };
  /// Wrenches on links.
  std::vector<LinkWrench> link_wrenches;
  /// Additional joint torques (N m or N), size dof() or empty.
  Eigen::VectorXd joint_torques;
};

/// A hook for external force elements (e.g. the collision device of chapter 4):
/// called whenever the plant evaluates forces, with the current time and joint
/// state. It must be a smooth function of (t, q, qd) for the integrator's error
/// control to work.
class ExternalForceElement {
 public:
  virtual ~ExternalForceElement() = default;
  /// Fills `loads` (cleared before the call).
  virtual void apply(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     ExternalLoads& loads) const = 0;
};

/// Options of SimbodyPlant::create().
struct PlantOptions {
  /// Gravitational acceleration in the world frame, m/s^2.
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  /// Whether to apply the URDF's viscous joint damping (<dynamics damping>).
  bool joint_damping = false;
  /// Relative accuracy of the error-controlled integrator (Runge-Kutta-Merson).
  double integrator_accuracy = 1e-8;
  /// External force elements, evaluated in the order given.
  std::vector<std::shared_ptr<const ExternalForceElement>> external_forces;
};

/// A named frame on a link: `link` is a URDF link name, `link_H_frame` an
/// optional fixed offset.
struct FrameSpec {
  /// URDF link name.
  std::string link;
  /// Constant pose of the frame in the link frame.
  spatial::SE3 link_H_frame;
};

/// The Simbody model of a URDF robot and its simulation state. Not real-time:
/// every call may allocate.
class SimbodyPlant {
 public:
  /// Builds the plant from the URDF at `path`. On failure returns nullptr and
  /// sets `error` to `FILE: error: WHAT`.
  [[nodiscard]] static std::unique_ptr<SimbodyPlant> create(const std::string& path,
                                                            const PlantOptions& options,
                                                            std::string& error);
  /// Releases the Simbody system.
  ~SimbodyPlant();
  SimbodyPlant(const SimbodyPlant&) = delete;
  SimbodyPlant& operator=(const SimbodyPlant&) = delete;

  /// Number of joint coordinates.
  [[nodiscard]] int dof() const noexcept;
  /// Joint names in coordinate order.
  [[nodiscard]] const std::vector<std::string>& joint_names() const noexcept;
  /// Lower position limits (rad or m); -infinity when none. Not enforced.
  [[nodiscard]] Eigen::VectorXd lower_limits() const;
  /// Upper position limits (rad or m); +infinity when none. Not enforced.
  [[nodiscard]] Eigen::VectorXd upper_limits() const;

  // Reference computations at a given configuration (they do not touch the
  // simulation state).

  /// Joint-space mass matrix M(q) (Simbody's calcM).
  [[nodiscard]] Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q) const;
  /// Gravity torques g(q): the residual of Simbody's inverse dynamics with
  /// qd = qdd = 0 under the gravity force element alone.
  [[nodiscard]] Eigen::VectorXd gravity_torques(const Eigen::VectorXd& q) const;
  /// Rigid-body inverse dynamics M qdd + C qd + g (no damping, no external
  /// forces), from Simbody's calcResidualForceIgnoringConstraints.
  [[nodiscard]] Eigen::VectorXd inverse_dynamics(const Eigen::VectorXd& q,
                                                 const Eigen::VectorXd& qd,
                                                 const Eigen::VectorXd& qdd) const;
  /// world_H_frame. Returns false (and leaves `out` alone) for an unknown link.
  [[nodiscard]] bool frame_pose(const Eigen::VectorXd& q, const FrameSpec& frame,
                                spatial::SE3& out) const;
  /// Hybrid Jacobian (rows (v, w): velocity of the frame origin and angular
  /// velocity, world axes) from Simbody's calcFrameJacobian. False for an
  /// unknown link.
  [[nodiscard]] bool hybrid_jacobian(const Eigen::VectorXd& q, const FrameSpec& frame,
                                     Eigen::MatrixXd& J) const;
  /// Body Jacobian (rows (v, w) in frame axes), the hybrid one rotated into
  /// the frame. False for an unknown link.
  [[nodiscard]] bool body_jacobian(const Eigen::VectorXd& q, const FrameSpec& frame,
                                   Eigen::MatrixXd& J) const;
  /// Kinetic energy 1/2 qd^T M(q) qd, J.
  [[nodiscard]] double kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  /// Gravitational potential energy (zero at world z = 0 for gravity along
  /// -z), J.
  [[nodiscard]] double potential_energy(const Eigen::VectorXd& q) const;

  // Simulation.

  /// Sets time to `t` and the joint state; clears the held torques.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t = 0.0);
  /// Holds `tau` (N m or N) constant from now on (zero-order hold).
  void set_joint_torques(const Eigen::VectorXd& tau);
  /// Integrates to time `t` (>= time()) with the held torques.
  void advance_to(double t);
  /// Current simulation time, s.
  [[nodiscard]] double time() const;
  /// Current joint positions, rad or m.
  [[nodiscard]] Eigen::VectorXd q() const;
  /// Current joint velocities, rad/s or m/s.
  [[nodiscard]] Eigen::VectorXd qd() const;
  /// The torques held now (N m or N).
  [[nodiscard]] const Eigen::VectorXd& joint_torques() const noexcept;
  /// Kinetic energy of the current state, J.
  [[nodiscard]] double current_kinetic_energy() const;
  /// Gravitational potential energy of the current state, J.
  [[nodiscard]] double current_potential_energy() const;

 private:
  struct Impl;
  explicit SimbodyPlant(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondc::validation
