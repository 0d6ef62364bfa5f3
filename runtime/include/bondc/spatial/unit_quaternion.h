#pragma once
/// @file
/// Unit quaternions from rotation matrices.

#include <cmath>

#include <Eigen/Core>

namespace bondc::spatial {

/// A unit quaternion Q = eta + eps (scalar part `w`, vector part `xyz`) for a
/// rotation a_R_b, with the Hamilton convention used by Eigen: a_R_b rotates
/// by angle theta about unit axis k (in a or b, the same) when
/// w = cos(theta/2) and xyz = k sin(theta/2). The sign is chosen with w >= 0,
/// so theta lies in [0, pi]. (Eq. 3.7 of the dissertation writes the vector
/// part with the opposite sign for the relative pose it uses; bondc keeps the
/// Hamilton sign and lets the caller negate.)
struct UnitQuaternion {
  /// Scalar part, cos(theta/2), >= 0.
  double w = 1.0;
  /// Vector part, k sin(theta/2).
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();

  /// The rotation matrix of this quaternion (exact for |Q| = 1).
  [[nodiscard]] Eigen::Matrix3d matrix() const noexcept {
    const double x = xyz.x(), y = xyz.y(), z = xyz.z();
    Eigen::Matrix3d r;
    r << 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),  //
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),   //
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y);
    return r;
  }
};

/// Converts a rotation matrix to a unit quaternion with Shepperd's method
/// (J. Guidance and Control 1(3), 1978): of the four candidates 4w^2, 4x^2,
/// 4y^2, 4z^2 (from the trace and the diagonal) it takes the square root of
/// the largest, so the division that follows is by a number >= 1/2 and the
/// result is accurate to rounding for every rotation, including theta = pi.
/// The result is normalised and has w >= 0. `R` must be a rotation matrix;
/// small non-orthogonality only perturbs the result to first order.
[[nodiscard]] inline UnitQuaternion quaternion_from_rotation(const Eigen::Matrix3d& R) noexcept {
  const double tr = R(0, 0) + R(1, 1) + R(2, 2);
  double w = 0.0, x = 0.0, y = 0.0, z = 0.0;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + tr);  // s = 4w
    w = 0.25 * s;
    x = (R(2, 1) - R(1, 2)) / s;
    y = (R(0, 2) - R(2, 0)) / s;
    z = (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(0, 0) - R(1, 1) - R(2, 2));  // s = 4x
    w = (R(2, 1) - R(1, 2)) / s;
    x = 0.25 * s;
    y = (R(0, 1) + R(1, 0)) / s;
    z = (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + R(1, 1) - R(0, 0) - R(2, 2));  // s = 4y
    w = (R(0, 2) - R(2, 0)) / s;
    x = (R(0, 1) + R(1, 0)) / s;
    y = 0.25 * s;
    z = (R(1, 2) + R(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + R(2, 2) - R(0, 0) - R(1, 1));  // s = 4z
    w = (R(1, 0) - R(0, 1)) / s;
    x = (R(0, 2) + R(2, 0)) / s;
    y = (R(1, 2) + R(2, 1)) / s;
    z = 0.25 * s;
  }
  const double sign = w < 0.0 ? -1.0 : 1.0;
  const double inv_norm = sign / std::sqrt(w * w + x * x + y * y + z * z);
  return UnitQuaternion{w * inv_norm, Eigen::Vector3d(x, y, z) * inv_norm};
}

}  // namespace bondc::spatial
