#pragma once
/// @file
/// Numeric forward kinematics and frame Jacobians over a RobotModel.

#include <Eigen/Core>

#include "bondc/dexterity/data.h"
#include "bondc/robot/robot_model.h"
#include "bondc/spatial/se3.h"

namespace bondc::dexterity {

/// In which axes a frame Jacobian expresses the frame's velocity.
enum class ReferenceFrame {
  /// The body Jacobian J_b (eq. 3.2): the body twist (v, w) of the frame, both
  /// parts in the frame's own axes (Pinocchio's LOCAL).
  kLocal,
  /// The hybrid Jacobian J_H (eq. 2.6): the velocity of the frame origin and
  /// the angular velocity, both in world axes (Pinocchio's
  /// LOCAL_WORLD_ALIGNED). Its rotational rows are the same for every frame on
  /// one body, which makes Lambda_eps^-1 independent of where the task frame
  /// sits on the body (appendix A.4).
  kLocalWorldAligned,
};

/// Computes data.parent_H_body and data.world_H_body at `q` (URDF
/// coordinates: rad for revolute joints, m for prismatic ones).
/// Precondition: q.size() == model.dof().
void forward_kinematics(const robot::RobotModel& model, Data& data, const Eigen::VectorXd& q);

/// world_H_frame from the body poses of the last forward_kinematics() call.
[[nodiscard]] spatial::SE3 frame_pose(const Data& data, const robot::Frame& frame);

/// The 6 x n Jacobian of `frame` in the given axes, from the body poses of the
/// last forward_kinematics() call. Columns of joints that do not move the
/// frame are zero. Units: v rows m/rad (revolute) or 1 (prismatic), w rows 1
/// or 0.
[[nodiscard]] Jacobian frame_jacobian(const robot::RobotModel& model, const Data& data,
                                      const robot::Frame& frame, ReferenceFrame reference);

}  // namespace bondc::dexterity
