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

/// A rigid body welded to a link (a tool or a carried load).
struct PayloadSpec {
  /// URDF link name.
  std::string link;
  /// Mass, kg (> 0).
  double mass = 0.0;
  /// Centre of mass in the link frame, m.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// Principal moments of inertia about the centre of mass, along the link
  /// frame's axes, kg m^2.
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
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
  /// Reflected rotor inertia per joint, kg m^2 (empty: none, the URDF's
  /// rigid bodies only). Each joint with a positive entry gets a motor
  /// rotor: a body on a pin in the joint's parent, coaxial with the joint,
  /// spinning at `gear_ratio` times the joint speed (a Simbody speed
  /// coupler), with axial inertia reflected_inertia / gear_ratio^2 and half
  /// that across the axis (a disk), and a mass of 1 mg on the axis (Simbody
  /// refuses inertia without mass). The URDF has no rotor data;
  /// the joint-space mass matrix of the simulated robot is then M(q) +
  /// diag(reflected_inertia), up to the rotor's tiny transverse inertia.
  /// The reference computations (mass_matrix() ... potential_energy())
  /// ignore the rotors; current_kinetic_energy() includes them.
  Eigen::VectorXd reflected_inertia;
  /// Gear ratio of the rotors.
  double gear_ratio = 100.0;
  /// Payloads. Unlike the rotors they are part of the rigid-body model, so
  /// the reference computations (mass_matrix() ... potential_energy())
  /// include them.
  std::vector<PayloadSpec> payloads;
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
  /// C(q, qd)^T qd, the term of the momentum observer (= dT/dq at fixed
  /// qd): M'(q, qd) qd - C(q, qd) qd, with C qd from inverse_dynamics() and
  /// M' = dM(q + s qd)/ds at s = 0 by a central difference (a step of 1e-5 rad
  /// along qd: 4e-10 relative at worst on random iiwa states, experiments_test).
  [[nodiscard]] Eigen::VectorXd coriolis_transpose(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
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

  /// Sets time to `t` and the joint state; clears the held torques and
  /// releases the brakes.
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

  // Brakes (the stop reaction of chapter 4.2.1).

  /// Engages every joint's brake from now on. A slipping brake is a Coulomb
  /// friction torque of magnitude `holding_torque[i]` opposing the joint
  /// velocity, regularised as -holding_torque[i] tanh(qd_i / slip_velocity)
  /// so that the error-controlled integrator sees a smooth force. After
  /// every internal integrator step a joint slower than 2 slip_velocity is
  /// locked at its position (a Simbody position-level lock: the brake sticks
  /// and holds whatever load it carries); the kinetic energy the lock removes
  /// (below 2 slip_velocity^2 times the joint inertia) is added to
  /// brake_lock_energy(). Brakes stay engaged until reset().
  void engage_brakes(const Eigen::VectorXd& holding_torque, double slip_velocity = 0.01);
  /// Whether engage_brakes() was called since the last reset().
  [[nodiscard]] bool brakes_engaged() const noexcept;
  /// Number of joints whose brake sticks (locked).
  [[nodiscard]] int locked_joints() const noexcept;
  /// Kinetic energy removed by the locks so far, J.
  [[nodiscard]] double brake_lock_energy() const noexcept;

 private:
  struct Impl;
  explicit SimbodyPlant(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace bondc::validation
