#pragma once
/// @file
/// Twists (elements of se(3)) in (v, w) ordering.

#include <Eigen/Core>

namespace bondc::spatial {

/// A 6-vector in bondc's spatial ordering: linear part first, angular second.
using Vector6 = Eigen::Matrix<double, 6, 1>;
/// A 6x6 matrix acting on Vector6 in (v, w) ordering.
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// A twist xi = (v, w) in Murray-Li-Sastry ordering: `v` (m/s) first, `w`
/// (rad/s) second.
///
/// A twist carries no frames itself; its name says which. The *body* twist
/// b_xi of frame b relative to frame 0 is b_H_0 * d/dt(0_H_b) in vector form:
/// `w` is the angular velocity of b expressed in b and `v` the velocity of b's
/// origin expressed in b (eq. 3.2 of the dissertation). The *spatial* twist
/// 0_H_b-dot * b_H_0 has `w` in frame 0 and `v` the velocity of the point fixed
/// to b that coincides with 0's origin.
struct Twist {
  /// Linear part, m/s.
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  /// Angular part, rad/s.
  Eigen::Vector3d w = Eigen::Vector3d::Zero();

  /// The twist as a 6-vector (v, w).
  [[nodiscard]] Vector6 vector() const noexcept {
    Vector6 x;
    x << v, w;
    return x;
  }

  /// Builds a twist from a 6-vector in (v, w) ordering.
  [[nodiscard]] static Twist from_vector(const Vector6& x) noexcept {
    return Twist{x.head<3>(), x.tail<3>()};
  }
};

}  // namespace bondc::spatial
