#pragma once
/// @file
/// Cartesian damping designed from the stiffness and the task inertia
/// (sec. 3.4.3, eqs. 3.34-3.35; Albu-Schaeffer et al. 2003).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/LU>

#include "bondc/control/flags.h"
#include "bondc/linalg/symmetric_eigen3.h"

namespace bondc::control {

/// Parameters of the damping design.
struct CartesianDampingParams {
  /// Damping ratios D_zeta = diag(zeta) of eq. (3.34a), translation, in [0, 1]
  /// for (sub-)critical damping. Default 0.8 (tables F.1, G.2).
  Eigen::Vector3d zeta_p = Eigen::Vector3d::Constant(0.8);
  /// The same for rotation (eq. 3.34b).
  Eigen::Vector3d zeta_eps = Eigen::Vector3d::Constant(0.8);
  /// Upper bound on the singular values of Lambda_p(q) (kg): they grow
  /// without bound towards singularities, and sec. 3.4.3 asks for a
  /// threshold. 100 kg is about four times the iiwa's own mass, well above
  /// its task masses away from singularities (a few kg).
  double max_mass = 100.0;
  /// Upper bound on the singular values of Lambda_eps(q) (kg m^2).
  double max_inertia = 10.0;
};

/// One 3x3 block of the design, with what the design had to clamp.
struct DampingBlock {
  /// B_p or B_eps (N s/m or N m s), symmetric positive semi-definite.
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();
  /// The task inertia used, Lambda_x = (Lambda_x^-1)^-1 with its singular
  /// values capped (kg or kg m^2); zero when K is zero (B = 0, nothing to
  /// design).
  Eigen::Matrix3d lambda = Eigen::Matrix3d::Zero();
  /// kClamped: an inertia singular value was capped, or K had a negative
  /// eigenvalue beyond rounding (set to zero). kIndefinite: eq. (3.34)
  /// itself was indefinite (it can be, for anisotropic K and Lambda that do
  /// not commute); its negative eigenvalues were set to zero, which is the
  /// nearest semi-definite matrix and keeps the damper dissipative.
  /// kNonFiniteInput: B is zero.
  Flags flags;
};

namespace detail {

/// sqrt of a symmetric positive semi-definite 3x3 matrix through its
/// eigen-decomposition (for symmetric PSD matrices the same as through its
/// singular values), negative eigenvalues beyond rounding flagged.
inline Eigen::Matrix3d psd_sqrt(const Eigen::Matrix3d& A, Flags& flags) noexcept {
  if (A.isDiagonal(0.0) && (A.diagonal().array() >= 0.0).all()) {
    return A.diagonal().cwiseSqrt().asDiagonal();  // K = diag(k), the unshaped springs: exact
  }
  const linalg::SymmetricEigen3 eig = linalg::symmetric_eigen3(0.5 * (A + A.transpose()));
  const Eigen::Vector3d& v = eig.values;
  const double scale = v.cwiseAbs().maxCoeff();
  Eigen::Vector3d r;
  for (int i = 0; i < 3; ++i) {
    if (v[i] < -64.0 * Eigen::NumTraits<double>::epsilon() * scale) {
      flags |= Flag::kClamped;
    }
    r[i] = v[i] > 0.0 ? std::sqrt(v[i]) : 0.0;
  }
  return eig.vectors * r.asDiagonal() * eig.vectors.transpose();
}

}  // namespace detail

/// Eq. (3.34) for one block: B = sqrt(Lambda) D_zeta sqrt(K') + sqrt(K')
/// D_zeta sqrt(Lambda), with `lambda_inv_block` the translational or
/// rotational 3x3 block of the task's Lambda(q)^-1 (1/kg or 1/(kg m^2)),
/// `K` the (possibly scaled) stiffness, `zeta` the diagonal of D_zeta and
/// `max_value` the cap on Lambda's singular values. Lambda = U diag(1/s) U^T
/// from the eigen-decomposition U diag(s) U^T of the block, each 1/s capped
/// at `max_value` (s <= 0 gives the cap). `mobility`, when given and finite,
/// is that decomposition, symmetric_eigen3(0.5 (A + A^T)) of the block, as
/// the caller has it already (a shaped spring's
/// PrincipalStiffnessScaling::reference): it is not computed again.
[[nodiscard]] inline DampingBlock damping_block(const Eigen::Matrix3d& lambda_inv_block, const Eigen::Matrix3d& K,
                                                const Eigen::Vector3d& zeta, double max_value,
                                                const linalg::SymmetricEigen3* mobility = nullptr) noexcept {
  DampingBlock out;
  if (!lambda_inv_block.allFinite() || !K.allFinite() || !zeta.allFinite() || !(max_value > 0.0) ||
      !std::isfinite(max_value)) {
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  if (K.isZero(0.0)) {
    return out;  // no spring, no damper (a translational-only task's B_eps)
  }
  const linalg::SymmetricEigen3 eig =
      mobility != nullptr && mobility->finite
          ? *mobility
          : linalg::symmetric_eigen3(0.5 * (lambda_inv_block + lambda_inv_block.transpose()));
  Eigen::Vector3d inertia, root;
  for (int i = 0; i < 3; ++i) {
    const double s = eig.values[i];
    if (s * max_value > 1.0) {
      inertia[i] = 1.0 / s;
    } else {
      inertia[i] = max_value;  // also for s <= 0: no mobility, the cap
      out.flags |= Flag::kClamped;
    }
    root[i] = std::sqrt(inertia[i]);
  }
  const Eigen::Matrix3d& U = eig.vectors;
  out.lambda = U * inertia.asDiagonal() * U.transpose();
  const Eigen::Matrix3d sqrt_lambda = U * root.asDiagonal() * U.transpose();
  const Eigen::Matrix3d sqrt_K = detail::psd_sqrt(K, out.flags);
  const Eigen::Matrix3d A = sqrt_lambda * zeta.asDiagonal() * sqrt_K;
  const Eigen::Matrix3d B = A + A.transpose();  // eq. (3.34): sqrt(L) D sqrt(K) + sqrt(K) D sqrt(L)
  // Eq. (3.34) need not be semi-definite: keep its non-negative part. The
  // leading principal minors (Sylvester) decide the common positive definite
  // case cheaply (Eigen's LLT would do too, but its blocked solver has a heap
  // path that bondc rtcheck rightly reports).
  const double m2 = B(0, 0) * B(1, 1) - B(0, 1) * B(1, 0);
  if (B(0, 0) > 0.0 && m2 > 0.0 && B.determinant() > 0.0) {
    out.B = B;
    return out;
  }
  const linalg::SymmetricEigen3 eb = linalg::symmetric_eigen3(B);
  const double scale = eb.values.cwiseAbs().maxCoeff();
  if (eb.values[0] < -64.0 * Eigen::NumTraits<double>::epsilon() * scale) {
    out.flags |= Flag::kIndefinite;
    out.B = eb.vectors * eb.values.cwiseMax(0.0).asDiagonal() * eb.vectors.transpose();
  } else {
    out.B = B;
  }
  return out;
}

/// The Cartesian damping of one task.
struct CartesianDamping {
  /// B = diag(B_p, B_eps) (eq. 3.35), in the frame of lambda_inv's rows.
  Eigen::Matrix<double, 6, 6> B = Eigen::Matrix<double, 6, 6>::Zero();
  /// The two blocks with their flags.
  DampingBlock translational, rotational;
  /// The union of the blocks' flags.
  Flags flags;
};

/// Eqs. (3.34)-(3.35) for a task with mobility tensor `lambda_inv` =
/// J M^-1 J^T (6x6, the task's own, in the frame of its Jacobian) and
/// stiffnesses `K_p`, `K_eps`. A translational-only task passes K_eps = 0,
/// which gives B_eps = 0 as in experiment 1 (sec. 3.5.1). Scaling both
/// stiffnesses by kappa scales B by sqrt(kappa) (eq. 4.14).
/// `translational_mobility` and `rotational_mobility`: the blocks'
/// decompositions when the caller has them (damping_block()).
[[nodiscard]] inline CartesianDamping cartesian_damping(
    const Eigen::Matrix<double, 6, 6>& lambda_inv, const Eigen::Matrix3d& K_p, const Eigen::Matrix3d& K_eps,
    const CartesianDampingParams& params = {}, const linalg::SymmetricEigen3* translational_mobility = nullptr,
    const linalg::SymmetricEigen3* rotational_mobility = nullptr) noexcept {
  CartesianDamping out;
  out.translational = damping_block(lambda_inv.topLeftCorner<3, 3>(), K_p, params.zeta_p, params.max_mass,
                                    translational_mobility);  // eq. (3.34a)
  out.rotational = damping_block(lambda_inv.bottomRightCorner<3, 3>(), K_eps, params.zeta_eps, params.max_inertia,
                                 rotational_mobility);  // eq. (3.34b)
  out.B.topLeftCorner<3, 3>() = out.translational.B;
  out.B.bottomRightCorner<3, 3>() = out.rotational.B;
  out.flags = out.translational.flags | out.rotational.flags;
  return out;
}

}  // namespace bondc::control
