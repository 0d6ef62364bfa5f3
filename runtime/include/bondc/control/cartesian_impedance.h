#pragma once
/// @file
/// Cartesian impedance on SE(3) derived from a potential energy (sec. 3.2,
/// appendix D): the body wrench of a translational and a rotational spring
/// between a body frame b and an equilibrium frame e.

#include <Eigen/Core>

#include "bondc/control/flags.h"
#include "bondc/spatial/se3.h"
#include "bondc/spatial/unit_quaternion.h"
#include "bondc/spatial/wrench.h"

namespace bondc::control {

/// The displacement of a body frame b from an equilibrium frame e that the
/// potentials of eq. (3.8) are functions of.
struct SpringDisplacement {
  /// dp = b_R_0 (0_p_b - 0_p_e): the body origin relative to the equilibrium,
  /// in body axes (the sign of eq. D.2), m.
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  /// The unit quaternion (eta, eps) of b_R_e = 0_R_b^T 0_R_e, eta >= 0.
  spatial::UnitQuaternion b_Q_e;
};

/// dp and the quaternion of b_R_e for the body pose `world_H_body` (0_H_b)
/// and the equilibrium `world_H_equilibrium` (0_H_e). Finite inputs give
/// finite outputs (Shepperd's method normalises the quaternion).
[[nodiscard]] inline SpringDisplacement spring_displacement(const spatial::SE3& world_H_body,
                                                            const spatial::SE3& world_H_equilibrium) noexcept {
  const Eigen::Matrix3d Rt = world_H_body.R.transpose();
  return SpringDisplacement{Rt * (world_H_body.p - world_H_equilibrium.p),
                            spatial::quaternion_from_rotation(Rt * world_H_equilibrium.R)};
}

/// What cartesian_impedance() computes for one spring.
struct CartesianImpedance {
  /// F^imp = F_p + F_eps (eqs. D.1, D.7, D.14) in body coordinates (frame b,
  /// moment about b's origin): the wrench the spring exerts on the body, so
  /// that tau = J_b(q)^T F^imp with the body Jacobian of eq. (3.2), and
  /// F^imp . xi_b = -dU/dt for the body twist xi_b at a fixed equilibrium.
  spatial::Wrench wrench;
  /// U_p = 1/2 dp^T K_p dp (eq. 3.8, D.2), J.
  double energy_translational = 0.0;
  /// U_eps = 2 eps^T K_eps eps (eq. 3.8, D.8), J.
  double energy_rotational = 0.0;
  /// dp = b_R_0 (0_p_b - 0_p_e): the body origin relative to the equilibrium,
  /// in body axes (the sign of eq. D.2), m.
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  /// The unit quaternion (eta, eps) of b_R_e = 0_R_b^T 0_R_e, eta >= 0.
  spatial::UnitQuaternion b_Q_e;
  /// kNonFiniteInput: an input was NaN or Inf; wrench and energies are zero.
  Flags flags;

  /// U = U_p + U_eps, J.
  [[nodiscard]] double energy() const noexcept { return energy_translational + energy_rotational; }
};

/// The spring of eq. (3.8) between the body pose `world_H_body` (0_H_b) and
/// the equilibrium `world_H_equilibrium` (0_H_e), with stiffnesses `K_p`
/// (N/m) and `K_eps` (N m; the rotational potential is 2 eps^T K_eps eps with
/// |eps| = sin(theta/2)) expressed in body axes.
///
/// Translation (D.7): F_p = (-K_p dp, skew(dp) K_p dp).
/// Rotation (D.14): F_eps = (0, 2 E^T K_eps eps) with E = eta I - skew(eps)
/// (D.11), where eta and eps are the scalar and vector part of the
/// quaternion of b_R_e. (The text calls eta an angle and eps an axis; the
/// rate relation D.10 it rests on, eps' = -1/2 E w_b, holds for the
/// quaternion parts, and only then is F_eps the gradient of U_eps.) The
/// potential and the wrench are the same for Q and -Q, so they are smooth on
/// SO(3), also at theta = pi; nothing divides by the rotation axis, so a
/// zero rotation needs no special case.
///
/// Only the symmetric parts of K_p and K_eps enter: the potential sees
/// nothing else, and with them the wrench is exactly minus the gradient of
/// the returned energy (D.7 and D.14 assume symmetric stiffnesses).
/// Rotation matrices are used as given (Shepperd's method normalises the
/// quaternion, so a slightly non-orthogonal R only perturbs the result).
[[nodiscard]] inline CartesianImpedance cartesian_impedance(const spatial::SE3& world_H_body,
                                                            const spatial::SE3& world_H_equilibrium,
                                                            const Eigen::Matrix3d& K_p,
                                                            const Eigen::Matrix3d& K_eps) noexcept {
  CartesianImpedance out;
  if (!world_H_body.R.allFinite() || !world_H_body.p.allFinite() ||
      !world_H_equilibrium.R.allFinite() || !world_H_equilibrium.p.allFinite() ||
      !K_p.allFinite() || !K_eps.allFinite()) {
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  const Eigen::Matrix3d Kp = 0.5 * (K_p + K_p.transpose());
  const Eigen::Matrix3d Ke = 0.5 * (K_eps + K_eps.transpose());
  const SpringDisplacement d = spring_displacement(world_H_body, world_H_equilibrium);
  out.dp = d.dp;
  out.b_Q_e = d.b_Q_e;
  const Eigen::Vector3d& eps = out.b_Q_e.xyz;
  const double eta = out.b_Q_e.w;

  const Eigen::Vector3d Kdp = Kp * out.dp;
  out.energy_translational = 0.5 * out.dp.dot(Kdp);           // eq. (D.2)
  const Eigen::Vector3d Keps = Ke * eps;
  out.energy_rotational = 2.0 * eps.dot(Keps);                // eq. (D.8)
  out.wrench.f = -Kdp;                                        // eq. (D.7)
  // E^T = eta I + skew(eps), since skew(eps)^T = -skew(eps) (eq. D.11).
  out.wrench.m = out.dp.cross(Kdp) + 2.0 * (eta * Keps + eps.cross(Keps));  // eqs. (D.7), (D.14)
  return out;
}

}  // namespace bondc::control
