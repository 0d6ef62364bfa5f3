#pragma once
/// @file
/// Rigid transforms (elements of SE(3)) as a rotation and a position.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bondc::spatial {

/// A rigid transform a_H_b in SE(3): the pose of frame b relative to frame a.
///
/// `R` is a_R_b (columns are b's unit axes expressed in a) and `p` is a_p_b
/// (the origin of b measured from a's origin, expressed in a), so that a point
/// with coordinates b_x in b has coordinates a_x = R b_x + p in a. This is the
/// homogeneous matrix [R p; 0 1] of eq. 3.5 of the dissertation; names in bondc
/// spell the frames as `a_H_b` (Pinocchio's `aMb`).
struct SE3 {
  /// Rotation a_R_b (orthonormal, det +1). Unitless.
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  /// Position a_p_b of b's origin in a, in metres.
  Eigen::Vector3d p = Eigen::Vector3d::Zero();

  /// The identity transform (b coincides with a).
  [[nodiscard]] static SE3 identity() noexcept { return {}; }

  /// The transform of a URDF `<origin xyz rpy>`: p = xyz (m) and, about the
  /// fixed axes of a, R = Rz(yaw) Ry(pitch) Rx(roll) with rpy = (roll, pitch,
  /// yaw) in rad.
  [[nodiscard]] static SE3 from_xyz_rpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) noexcept {
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    return SE3{R, xyz};
  }

  /// Composition: (a_H_b * b_H_c) = a_H_c.
  [[nodiscard]] SE3 operator*(const SE3& b_H_c) const noexcept {
    return SE3{R * b_H_c.R, R * b_H_c.p + p};
  }

  /// Inverse: a_H_b.inverse() = b_H_a = [R^T, -R^T p].
  [[nodiscard]] SE3 inverse() const noexcept {
    const Eigen::Matrix3d Rt = R.transpose();
    return SE3{Rt, -(Rt * p)};
  }

  /// Maps a point from b to a coordinates: a_x = R b_x + p (metres).
  [[nodiscard]] Eigen::Vector3d act(const Eigen::Vector3d& b_x) const noexcept {
    return R * b_x + p;
  }

  /// The 4x4 homogeneous matrix [R p; 0 0 0 1].
  [[nodiscard]] Eigen::Matrix4d homogeneous() const noexcept {
    Eigen::Matrix4d h = Eigen::Matrix4d::Identity();
    h.topLeftCorner<3, 3>() = R;
    h.topRightCorner<3, 1>() = p;
    return h;
  }
};

}  // namespace bondc::spatial
