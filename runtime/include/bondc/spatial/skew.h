#pragma once
/// @file
/// The hat map R^3 -> so(3) and its inverse.

#include <Eigen/Core>

namespace bondc::spatial {

/// Returns the skew-symmetric matrix S(v) with S(v) x = v.cross(x) for every x
/// (the "tilde" of eq. 3.4 of the dissertation). No frame change: S(v) is
/// expressed in the frame in which v is expressed.
[[nodiscard]] inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return s;
}

/// Inverse of skew(): returns v such that skew(v) equals the skew-symmetric part
/// of `s`, i.e. (s - s^T) / 2. For an exactly skew-symmetric `s` this is the
/// exact inverse; the symmetric part (numerical noise) is discarded.
[[nodiscard]] inline Eigen::Vector3d unskew(const Eigen::Matrix3d& s) noexcept {
  return {0.5 * (s(2, 1) - s(1, 2)), 0.5 * (s(0, 2) - s(2, 0)),
          0.5 * (s(1, 0) - s(0, 1))};
}

}  // namespace bondc::spatial
