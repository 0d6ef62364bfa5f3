#pragma once
/// @file
/// The desired pose and twist a trajectory generator returns at one instant.

#include <Eigen/Core>

namespace bondc::control {

/// Desired end-effector motion at one instant, world axes: position (m),
/// linear velocity (m/s) and acceleration (m/s^2) of the frame origin,
/// rotation world_R_frame and angular velocity (rad/s). Trivially copyable,
/// fixed size.
struct CartesianReference {
  /// Desired position, m.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  /// Desired linear velocity, m/s.
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  /// Desired linear acceleration, m/s^2.
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  /// Desired orientation world_R_frame.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  /// Desired angular velocity, rad/s (world axes).
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
};

}  // namespace bondc::control
