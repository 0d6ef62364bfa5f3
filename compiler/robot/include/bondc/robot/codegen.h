#pragma once
/// @file
/// Generation of one specialised C++ header per robot: kinematics, Jacobians
/// and rigid-body dynamics, unrolled with the model's constants folded in.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/robot/robot_model.h"

namespace bondc::robot {

/// Options of generate_robot_header().
struct CodegenOptions {
  /// Frames that get pose and Jacobian functions; each must be a frame of the
  /// model (a URDF link name, or a frame added with RobotModel::add_frame).
  std::vector<std::string> frames;
  /// Gravitational acceleration in the world (base) frame, m/s^2.
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  /// C++ namespace of the generated code; empty means bondc::robots::<robot name>.
  std::string cpp_namespace;
  /// How the banner names the URDF (e.g. the path given to the tool).
  std::string source_label;
  /// The command line the banner records, so a reader can regenerate the file.
  std::string command_line;
  /// Gravity is an argument (`const Eigen::Vector3d& gravity`, world frame,
  /// m/s^2) of potential_energy(), gravity_torques() and inverse_dynamics()
  /// instead of `gravity` folded in as a constant, so that one header serves
  /// models that differ in gravity; kGravity is then not declared.
  bool gravity_argument = false;
  /// When non-empty, the header only declares the functions and
  /// CodegenResult::source defines them, including the header under this
  /// name: the source is compiled once, the header stays cheap to include.
  std::string out_of_line_header_name;
};

/// The outcome of generate_robot_header(): the header text, or an error.
struct CodegenResult {
  /// The generated header when `error` is empty.
  std::string header;
  /// The definitions, with CodegenOptions::out_of_line_header_name only.
  std::string source;
  /// Error message naming the model file and element; empty on success.
  std::string error;
};

/// Generates the header. Functions in it (all noexcept, fixed-size Eigen, no
/// heap allocation; q in rad or m, world = URDF root link frame):
///  - link_poses(q): world_H_link of every URDF link (forward kinematics);
///  - pose_<frame>(q), body_jacobian_<frame>(q), hybrid_jacobian_<frame>(q);
///  - mass_matrix(q) (composite rigid body algorithm), potential_energy(q);
///  - gravity_torques(q), coriolis_torques(q, qd) = C(q, qd) qd and
///    inverse_dynamics(q, qd, qdd) (recursive Newton-Euler);
///  - kinetic_energy_gradient(q, qd) = dT/dq, for the (q, p) state of the
///    port-Hamiltonian robot element.
/// The C++ identifier the generated code uses for a robot or frame name
/// (pose_<identifier>, bondc::robots::<identifier>): characters other than
/// letters, digits and '_' become '_'.
[[nodiscard]] std::string cpp_identifier(const std::string& name);

[[nodiscard]] CodegenResult generate_robot_header(const RobotModel& model,
                                                  const CodegenOptions& options);

}  // namespace bondc::robot
