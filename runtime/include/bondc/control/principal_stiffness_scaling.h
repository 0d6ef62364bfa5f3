#pragma once
/// @file
/// Scaling a 3x3 stiffness along the principal directions of a consistent
/// mobility block: the step that constrained task masses (eqs. 3.23-3.25) and
/// constrained task inertias (eqs. 3.30-3.32) share.

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "bondc/control/flags.h"
#include "bondc/linalg/symmetric_eigen3.h"

namespace bondc::control {

/// A stiffness scaled along principal directions, with what led to it.
struct PrincipalStiffnessScaling {
  /// K' (eq. 3.25 or 3.32 in the form below), symmetric positive
  /// semi-definite when K is.
  Eigen::Matrix3d K_scaled = Eigen::Matrix3d::Zero();
  /// Principal directions u_j (columns, unit length), largest mobility first.
  Eigen::Matrix3d directions = Eigen::Matrix3d::Identity();
  /// u_j^T Lambda^{ic,-1} u_j: the mobility along u_j (1/kg or 1/(kg m^2)).
  Eigen::Vector3d mobilities = Eigen::Vector3d::Zero();
  /// 1/mobility: the constrained task mass (kg, eq. 3.21) or inertia (kg m^2,
  /// eq. 3.28) along u_j; +infinity where unbounded.
  Eigen::Vector3d values = Eigen::Vector3d::Zero();
  /// k_u = u_j^T K u_j (eqs. 3.23, 3.30).
  Eigen::Vector3d stiffnesses = Eigen::Vector3d::Zero();
  /// gamma_j (eq. 3.24) or mu_r (eq. 3.31), in [0, 1].
  Eigen::Vector3d factors = Eigen::Vector3d::Ones();
  /// Directions whose mobility is at most the tolerance times the largest
  /// mobility of the unconstrained block: no consistent motion, factor 0.
  Eigen::Matrix<bool, 3, 1> unbounded = Eigen::Matrix<bool, 3, 1>::Constant(false);
  /// The decomposition of the reference block (symmetric part), whose
  /// largest eigenvalue scales the tolerance: the task's damper designs for
  /// the same block and reuses it (cartesian_damping()). Not finite when
  /// the inputs were not.
  linalg::SymmetricEigen3 reference;
  /// kConflict (a factor below 1), kUnbounded, kNonFiniteInput (K_scaled is
  /// zero: no stiffness rather than an unchecked one).
  Flags flags;
};

namespace detail {

/// The result for an invalid parameter (a, m_rob or b): no stiffness, flagged.
inline PrincipalStiffnessScaling invalid_scaling() noexcept {
  PrincipalStiffnessScaling out;
  out.flags = Flag::kNonFiniteInput;
  out.factors.setZero();
  return out;
}

/// Eigen-decomposition of the mobility block and the congruence
/// K' = G K G with G = sum_j sqrt(f_j) u_j u_j^T. Along every principal
/// direction u_j^T K' u_j = f_j u_j^T K u_j, which is eqs. (3.24)-(3.25)
/// (and 3.31-3.32); for K aligned with the u_j (K = k I in every experiment
/// of the dissertation) K' is exactly eq. (3.25). For K not aligned, eq. (3.25)
/// as printed would drop K's off-diagonal terms in the u basis even when no
/// direction is in conflict; G K G leaves K unchanged when every f_j = 1 and,
/// more generally, unchanged on the span of the directions with f_j = 1.
/// G depends only on the eigenspaces (equal mobilities get equal factors),
/// not on the basis the solver picks within them.
template <class Factor>
PrincipalStiffnessScaling principal_scaling(const Eigen::Matrix3d& mobility_block,
                                            const Eigen::Matrix3d& reference_block, const Eigen::Matrix3d& K,
                                            double tolerance, Factor factor) noexcept {
  if (!mobility_block.allFinite() || !reference_block.allFinite() || !K.allFinite()) {
    return invalid_scaling();
  }
  PrincipalStiffnessScaling out;
  const Eigen::Matrix3d Ks = 0.5 * (K + K.transpose());
  const linalg::SymmetricEigen3 eig =
      linalg::symmetric_eigen3(0.5 * (mobility_block + mobility_block.transpose()));
  out.reference = linalg::symmetric_eigen3(0.5 * (reference_block + reference_block.transpose()));
  const double reference_max = out.reference.values[2];
  for (int j = 0; j < 3; ++j) {
    // Ascending eigenvalues: the largest mobility (smallest mass) first.
    out.directions.col(j) = eig.vectors.col(2 - j);
    const double m = eig.values[2 - j];
    out.mobilities[j] = m;
    out.unbounded[j] = !(reference_max > 0.0) || !(m > tolerance * reference_max);
    out.values[j] = out.unbounded[j] ? std::numeric_limits<double>::infinity() : 1.0 / m;
    out.stiffnesses[j] = out.directions.col(j).dot(Ks * out.directions.col(j));
  }
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    double f = out.unbounded[j] ? 0.0 : factor(out, j);
    f = f < 0.0 ? 0.0 : (f > 1.0 ? 1.0 : f);
    out.factors[j] = f;
    if (out.unbounded[j]) {
      out.flags |= Flag::kUnbounded;
    }
    if (f < 1.0) {
      out.flags |= Flag::kConflict;
    }
    G += std::sqrt(f) * out.directions.col(j) * out.directions.col(j).transpose();
  }
  out.K_scaled = G * Ks * G;
  out.K_scaled = (0.5 * (out.K_scaled + out.K_scaled.transpose())).eval();
  return out;
}

}  // namespace detail

}  // namespace bondc::control
