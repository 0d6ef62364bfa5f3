#pragma once
/// @file
/// Wrenches (elements of se*(3)) in (f, m) ordering, dual to twists.

#include <Eigen/Core>

#include "bondc/spatial/twist.h"

namespace bondc::spatial {

/// A wrench F = (f, m): force `f` (N) first, moment `m` (N m) second, so that
/// the power delivered to a body moving with twist xi is F . xi = f.v + m.w
/// when both are expressed in the same frame (dual pairing of se*(3) and
/// se(3)). A body wrench b_F is expressed in frame b with the moment taken
/// about b's origin.
struct Wrench {
  /// Force, N.
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  /// Moment about the frame's origin, N m.
  Eigen::Vector3d m = Eigen::Vector3d::Zero();

  /// The wrench as a 6-vector (f, m).
  [[nodiscard]] Vector6 vector() const noexcept {
    Vector6 x;
    x << f, m;
    return x;
  }

  /// Builds a wrench from a 6-vector in (f, m) ordering.
  [[nodiscard]] static Wrench from_vector(const Vector6& x) noexcept {
    return Wrench{x.head<3>(), x.tail<3>()};
  }

  /// Power (W) of this wrench on `xi`; both must be expressed in one frame.
  [[nodiscard]] double power(const Twist& xi) const noexcept {
    return f.dot(xi.v) + m.dot(xi.w);
  }
};

}  // namespace bondc::spatial
