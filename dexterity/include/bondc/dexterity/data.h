#pragma once
/// @file
/// The scratch memory and results of the dexterity algorithms for one
/// RobotModel (Pinocchio's Model/Data split: the model is read-only, the data
/// is sized once for it and overwritten by every call).
///
/// The dexterity layer is an offline analysis tool: it works on a RobotModel
/// loaded at run time from any URDF, so joint-space quantities use
/// dynamic-size Eigen types. Task-space quantities whose size the mathematics
/// fixes (6x6, 3x3) are fixed-size. Nothing here is meant for a real-time
/// loop; the generated headers (generated/robots/) are.

#include <vector>

#include <Eigen/Core>

#include "bondc/robot/robot_model.h"
#include "bondc/spatial/se3.h"
#include "bondc/spatial/twist.h"

namespace bondc::dexterity {

/// A frame Jacobian: rows (v, w), one column per joint coordinate.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Per-robot workspace, written by forward_kinematics() and mass_matrix().
struct Data {
  /// Sizes every member for `model`.
  explicit Data(const robot::RobotModel& model);

  /// parent_H_body(q) of each body (joint placement times joint motion).
  std::vector<spatial::SE3> parent_H_body;
  /// world_H_body(q) of each body, the base (URDF root link) being the world.
  std::vector<spatial::SE3> world_H_body;
  /// Composite spatial inertia of the subtree of each body, in the body frame
  /// about its origin, (f, m) x (v, w) ordering; scratch of the CRBA.
  std::vector<spatial::Matrix6> composite_inertia;
  /// Joint-space mass matrix M(q) in the URDF coordinates (rad, m), n x n.
  Eigen::MatrixXd M;
};

}  // namespace bondc::dexterity
