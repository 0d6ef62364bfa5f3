#pragma once
/// @file
/// Joint damping from Cartesian task dampers, completed on the automatically
/// detected nullspace (sec. 3.4.3, eqs. 3.36-3.40).

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "bondc/control/flags.h"
#include "bondc/control/precompiled_kernels.h"
#include "bondc/control/task_inertia.h"
#include "bondc/linalg/cholesky.h"

namespace bondc::control {

/// Nullspace damper beta^ns of table F.1 (kg m^2/s, i.e. N m s/rad).
inline constexpr double kDefaultNullspaceDamping = 1.2;

/// Adds a task's damping mapped into joint space, J^T B J (eq. 3.36), to the
/// superposition B_q^su (eq. 3.37). `J` is the task Jacobian whose rows `B`
/// is expressed in (6 x N, body Jacobian for body-frame B).
template <int N>
void add_task_damping(Eigen::Matrix<double, N, N>& B_q_su, const Eigen::Matrix<double, 6, N>& J,
                      const Eigen::Matrix<double, 6, 6>& B) noexcept {
  // A damper of eq. (3.35) is block diagonal, diag(B_p, B_eps), and a task
  // without a rotational spring has B_eps = 0: sum J_k^T B_k J_k over the
  // non-zero blocks (coefficient-wise products: small enough that Eigen's
  // GEMM path, which it takes from 20 rows + columns + depth, costs more).
  if (!B.template topRightCorner<3, 3>().isZero(0.0) || !B.template bottomLeftCorner<3, 3>().isZero(0.0)) {
    B_q_su.noalias() += Eigen::Matrix<double, N, 6>(J.transpose() * B).lazyProduct(J);
    return;
  }
  for (int k = 0; k < 6; k += 3) {
    const Eigen::Matrix3d Bk = B.template block<3, 3>(k, k);
    if (Bk.isZero(0.0)) {
      continue;
    }
    const Eigen::Matrix<double, 3, N> Jk = J.template middleRows<3>(k);
    B_q_su.noalias() += Eigen::Matrix<double, N, 3>(Jk.transpose() * Bk).lazyProduct(Jk);
  }
}

/// The completed joint damping.
template <int N>
struct JointDamping {
  /// B_q' (eq. 3.40), symmetric positive definite when beta_ns > 0.
  Eigen::Matrix<double, N, N> B_q = Eigen::Matrix<double, N, N>::Zero();
  /// The completion alone, B_q' - B_q^su = beta_ns U_0 U_0^T - U_0 diag(beta_0)
  /// U_0^T, written as beta_ns U_0 U_0^T: the numerically zero beta_0 it
  /// replaces are dropped, so B_ns is positive semi-definite by construction
  /// and damps only the joint velocities that move no task.
  Eigen::Matrix<double, N, N> B_ns = Eigen::Matrix<double, N, N>::Zero();
  /// Dimension of the nullspace found and damped with beta_ns.
  int nullspace_dimension = 0;
  /// kNonFiniteInput: B_q is beta_ns I (nullspace_dimension N), or zero when
  /// beta_ns itself is not finite and positive.
  Flags flags;
};

/// Eqs. (3.38)-(3.40): diagonalises B_q^su = U diag(beta) U^T and replaces
/// every beta_s that is zero, i.e. at most `tolerance` times the largest
/// beta (numerically zero: the rounding in J^T B J and in the solver leaves
/// ~N eps times the largest; the default is kRankTolerance, which on B's
/// eigenvalues is ~3e-5 on J's singular values, as for the projectors) by
/// `beta_ns`. The added damping beta_ns U_0 U_0^T acts only on joint
/// velocities that move no task: U_0 spans the common nullspace of every
/// J^i with positive-definite B^i, so (B_q' - B_q^su) J^{iT} = 0.
template <int N>
[[nodiscard]] JointDamping<N> complete_nullspace_damping(const Eigen::Matrix<double, N, N>& B_q_su,
                                                         double beta_ns = kDefaultNullspaceDamping,
                                                         double tolerance = kRankTolerance) noexcept {
  JointDamping<N> out;
  if (!std::isfinite(beta_ns) || !(beta_ns >= 0.0)) {
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  if (!B_q_su.allFinite()) {
    out.B_q = beta_ns * Eigen::Matrix<double, N, N>::Identity();
    out.B_ns = out.B_q;
    out.nullspace_dimension = N;
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  const Eigen::Matrix<double, N, N> B_sym = 0.5 * (B_q_su + B_q_su.transpose());
  // The common case needs no eigen-decomposition: when B_q^su is certainly
  // far from singular, no eigenvalue is replaced. Certificate: every
  // eigenvalue lies in [1 / trace(B^-1), trace(B)], so 1 / trace(B^-1) >
  // tolerance * trace(B) proves beta_min > tolerance * beta_max (a B that
  // is not positive definite fails it).
  if (linalg::smallest_eigenvalue_bound<N>(B_sym) > tolerance * B_sym.trace()) {
    out.B_q = B_sym;
    return out;
  }
  // rtcheck: allow(heap, exception) reason: Eigen's tridiagonalisation allocates only for temporaries above EIGEN_STACK_ALLOCATION_LIMIT (128 KiB) and throws only on size overflow; a fixed N of a few dozen joints never does (runtime_control_no_allocation_test)
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig(B_sym);
  Eigen::Matrix<double, N, 1> beta = eig.eigenvalues();   // eq. (3.38)
  Eigen::Matrix<double, N, 1> added = Eigen::Matrix<double, N, 1>::Zero();
  const double largest = beta[N - 1];
  for (int s = 0; s < N; ++s) {
    if (!(beta[s] > tolerance * largest)) {               // eq. (3.39)
      beta[s] = beta_ns;
      added[s] = beta_ns;
      ++out.nullspace_dimension;
    }
  }
  out.B_q = eig.eigenvectors() * beta.asDiagonal() * eig.eigenvectors().transpose();  // eq. (3.40)
  out.B_ns = eig.eigenvectors() * added.asDiagonal() * eig.eigenvectors().transpose();
  return out;
}

#ifdef BONDC_PRECOMPILED_KERNELS
// Compiled once in bondc_runtime_kernels for BONDC_PRECOMPILED_KERNELS_DOF joints
// (precompiled_kernels.cpp; docs/design.md, "Precompiled kernels").
extern template JointDamping<BONDC_PRECOMPILED_KERNELS_DOF> complete_nullspace_damping<BONDC_PRECOMPILED_KERNELS_DOF>(
    const Eigen::Matrix<double, BONDC_PRECOMPILED_KERNELS_DOF, BONDC_PRECOMPILED_KERNELS_DOF>&, double, double) noexcept;
#endif

}  // namespace bondc::control
