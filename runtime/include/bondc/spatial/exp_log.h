#pragma once
/// @file
/// Exponential and logarithm maps of SO(3) and SE(3) (exponential coordinates).

#include <cmath>

#include <Eigen/Core>

#include "bondc/spatial/se3.h"
#include "bondc/spatial/skew.h"
#include "bondc/spatial/twist.h"
#include "bondc/spatial/unit_quaternion.h"

namespace bondc::spatial {

namespace detail {
// Below kSmallAngle, sin(t)/t and (1-cos t)/t^2 use their Taylor series (the
// dropped t^4 terms are below 1e-17 relative). (t - sin t)/t^3 and the V^-1
// coefficient cancel more digits, so they switch to series (with the t^4 term)
// below kSeriesAngle, where the dropped t^6 terms are below 1e-16 relative.
inline constexpr double kSmallAngle = 1e-4;
inline constexpr double kSeriesAngle = 1e-2;
// 1 - cos(t) = 2 sin^2(t/2) avoids cancellation for small t.
[[nodiscard]] inline double one_minus_cos(double t) noexcept {
  const double s = std::sin(0.5 * t);
  return 2.0 * s * s;
}
}  // namespace detail

/// SO(3) exponential (Rodrigues' formula, Murray-Li-Sastry eq. 2.14):
/// exp(skew(w)) = I + sin(t)/t skew(w) + (1 - cos(t))/t^2 skew(w)^2, t = |w|.
/// `w` is a rotation vector (axis times angle, rad); the result rotates by
/// |w| about w.
[[nodiscard]] inline Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) noexcept {
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  double a = 0.0, b = 0.0;  // sin(t)/t and (1-cos(t))/t^2
  if (t < detail::kSmallAngle) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    a = std::sin(t) / t;
    b = detail::one_minus_cos(t) / t2;
  }
  const Eigen::Matrix3d W = skew(w);
  return Eigen::Matrix3d::Identity() + a * W + b * (W * W);
}

/// SO(3) logarithm: the rotation vector w with |w| in [0, pi] such that
/// exp_so3(w) = R. Computed through the unit quaternion (Shepperd) as
/// w = 2 atan2(|xyz|, qw) xyz/|xyz|, which stays accurate near theta = 0 and
/// theta = pi, where the trace formula acos((tr R - 1)/2) loses digits. At
/// exactly theta = pi either of the two equivalent vectors is returned.
[[nodiscard]] inline Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) noexcept {
  const UnitQuaternion q = quaternion_from_rotation(R);
  const double n = q.xyz.norm();
  if (n < detail::kSmallAngle) {
    // 2 atan2(n, w)/n = (2/w)(1 - n^2/(3 w^2)) + O(n^4); w ~ 1 here.
    return (2.0 / q.w) * (1.0 - n * n / (3.0 * q.w * q.w)) * q.xyz;
  }
  return (2.0 * std::atan2(n, q.w) / n) * q.xyz;
}

/// SE(3) exponential of a twist xi = (v, w) (Murray-Li-Sastry prop. 2.9 in the
/// form exp = [exp(w), V v], with V = I + (1-cos t)/t^2 W + (t - sin t)/t^3 W^2,
/// t = |w|). For a body twist held constant for unit time, exp(xi) is the
/// displacement 0_H_b(0)^-1 0_H_b(1).
[[nodiscard]] inline SE3 exp_se3(const Twist& xi) noexcept {
  const double t2 = xi.w.squaredNorm();
  const double t = std::sqrt(t2);
  double a = 0.0, b = 0.0, c = 0.0;  // sin(t)/t, (1-cos t)/t^2, (t - sin t)/t^3
  if (t < detail::kSmallAngle) {
    a = 1.0 - t2 / 6.0;
    b = 0.5 - t2 / 24.0;
  } else {
    a = std::sin(t) / t;
    b = detail::one_minus_cos(t) / t2;
  }
  if (t < detail::kSeriesAngle) {
    c = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    c = (t - std::sin(t)) / (t2 * t);
  }
  const Eigen::Matrix3d W = skew(xi.w);
  const Eigen::Matrix3d W2 = W * W;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  return SE3{I + a * W + b * W2, (I + b * W + c * W2) * xi.v};
}

/// SE(3) logarithm: the twist xi = (v, w), |w| in [0, pi], with exp_se3(xi) = H.
/// w = log_so3(H.R) and v = V^-1 p with
/// V^-1 = I - W/2 + (1/t^2)(1 - (t/2) cot(t/2)) W^2 (the same as
/// 1 - t sin t / (2 (1 - cos t)), without the cancellation in 1 - cos t).
[[nodiscard]] inline Twist log_se3(const SE3& H) noexcept {
  const Eigen::Vector3d w = log_so3(H.R);
  const double t2 = w.squaredNorm();
  const double t = std::sqrt(t2);
  double d = 0.0;
  if (t < detail::kSeriesAngle) {
    d = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  } else {
    const double h = 0.5 * t;
    d = (1.0 - h * std::cos(h) / std::sin(h)) / t2;
  }
  const Eigen::Matrix3d W = skew(w);
  const Eigen::Vector3d v = H.p - 0.5 * (W * H.p) + d * (W * (W * H.p));
  return Twist{v, w};
}

}  // namespace bondc::spatial
