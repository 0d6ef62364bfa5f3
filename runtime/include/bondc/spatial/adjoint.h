#pragma once
/// @file
/// The adjoint map of SE(3) on twists and its dual on wrenches.

#include "bondc/spatial/se3.h"
#include "bondc/spatial/skew.h"
#include "bondc/spatial/twist.h"
#include "bondc/spatial/wrench.h"

namespace bondc::spatial {

/// The adjoint matrix of a_H_b in (v, w) ordering (eq. 3.4 of the dissertation,
/// Murray-Li-Sastry eq. 2.58):
///
///     Ad(a_H_b) = [ R   skew(p) R ]
///                 [ 0       R     ]
///
/// It maps a twist expressed in b to the same twist expressed in a:
/// a_xi = Ad(a_H_b) b_xi.
[[nodiscard]] inline Matrix6 adjoint(const SE3& a_H_b) noexcept {
  Matrix6 ad;
  ad.topLeftCorner<3, 3>() = a_H_b.R;
  ad.topRightCorner<3, 3>() = skew(a_H_b.p) * a_H_b.R;
  ad.bottomLeftCorner<3, 3>().setZero();
  ad.bottomRightCorner<3, 3>() = a_H_b.R;
  return ad;
}

/// The inverse adjoint Ad(a_H_b)^-1 = Ad(b_H_a) (eq. 3.3):
///
///     [ R^T   -R^T skew(p) ]
///     [  0        R^T      ]
///
/// It maps a twist expressed in a to b: b_xi = Ad(a_H_b)^-1 a_xi.
[[nodiscard]] inline Matrix6 adjoint_inverse(const SE3& a_H_b) noexcept {
  const Eigen::Matrix3d Rt = a_H_b.R.transpose();
  Matrix6 ad;
  ad.topLeftCorner<3, 3>() = Rt;
  ad.topRightCorner<3, 3>() = -(Rt * skew(a_H_b.p));
  ad.bottomLeftCorner<3, 3>().setZero();
  ad.bottomRightCorner<3, 3>() = Rt;
  return ad;
}

/// Applies Ad(a_H_b) to a twist expressed in b without forming the 6x6 matrix:
/// w_a = R w_b, v_a = R v_b + p x (R w_b).
[[nodiscard]] inline Twist adjoint_apply(const SE3& a_H_b, const Twist& b_xi) noexcept {
  const Eigen::Vector3d w = a_H_b.R * b_xi.w;
  return Twist{a_H_b.R * b_xi.v + a_H_b.p.cross(w), w};
}

/// Applies Ad(a_H_b)^-1 to a twist expressed in a, giving it in b:
/// w_b = R^T w_a, v_b = R^T (v_a - p x w_a).
[[nodiscard]] inline Twist adjoint_inverse_apply(const SE3& a_H_b, const Twist& a_xi) noexcept {
  return Twist{a_H_b.R.transpose() * (a_xi.v - a_H_b.p.cross(a_xi.w)),
               a_H_b.R.transpose() * a_xi.w};
}

/// Transforms a wrench expressed in a (moment about a's origin) to b, so that
/// power is invariant: b_F = Ad(a_H_b)^T a_F, i.e. f_b = R^T f_a and
/// m_b = R^T (m_a + f_a x p).
[[nodiscard]] inline Wrench adjoint_transpose_apply(const SE3& a_H_b, const Wrench& a_F) noexcept {
  return Wrench{a_H_b.R.transpose() * a_F.f,
                a_H_b.R.transpose() * (a_F.m + a_F.f.cross(a_H_b.p))};
}

/// Transforms a wrench expressed in b (moment about b's origin) to a:
/// a_F = Ad(a_H_b)^-T b_F, i.e. f_a = R f_b and m_a = R m_b + p x f_a.
[[nodiscard]] inline Wrench adjoint_inverse_transpose_apply(const SE3& a_H_b,
                                                            const Wrench& b_F) noexcept {
  const Eigen::Vector3d f = a_H_b.R * b_F.f;
  return Wrench{f, a_H_b.R * b_F.m + a_H_b.p.cross(f)};
}

}  // namespace bondc::spatial
