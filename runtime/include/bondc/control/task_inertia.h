#pragma once
/// @file
/// The task inertia Lambda = (J M^-1 J^T)^-1 of eq. (3.13) as a generalised
/// inverse that stays bounded at singularities and does not depend on units.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "bondc/control/flags.h"
#include "bondc/control/task_rows.h"
#include "bondc/linalg/cholesky.h"
#include "bondc/linalg/symmetric_eigen3.h"

namespace bondc::control {

/// Threshold on the eigenvalues of the Jacobi-scaled mobility tensor (the
/// same as the dexterity analysis, bondc/dexterity/rank.h): rounding leaves
/// about 1e-15 at an exact singularity; 1e-9 keeps six orders of margin and
/// truncates directions within about sqrt(1e-9) ~ 3e-5 rad of one.
inline constexpr double kRankTolerance = 1e-9;

/// What task_inertia() computes.
template <int D>
struct TaskInertia {
  /// Lambda = S C^+ S: the generalised inverse of the mobility tensor.
  Eigen::Matrix<double, D, D> lambda = Eigen::Matrix<double, D, D>::Zero();
  /// Number of directions kept (eigenvalues of C above the tolerance).
  int rank = 0;
  /// kSingular: fewer directions kept than expected (a kinematic
  /// singularity or, for a consistent tensor, a task conflict).
  /// kNonFiniteInput: lambda is zero and rank 0.
  Flags flags;
};

/// The generalised inverse of a symmetric positive semi-definite mobility
/// tensor `lambda_inv` (D = 3 or 6, rows in blocks of three of one unit: v
/// then w), after Jacobi scaling: with S = diag(lambda_inv)^-1/2 the tensor
/// C = S lambda_inv S is dimensionless with a unit diagonal, its eigenvalues
/// below `tolerance` are truncated, and Lambda = S C^+ S. A row whose
/// diagonal entry is at most `tolerance` times the largest entry of
/// `reference` in its block of three is dropped (S_ii = 0); `reference` is
/// the diagonal of the tensor without constraints (for a consistent tensor
/// Lambda^{ic}(q)^-1, that of J^i M^-1 J^{iT}), so that the rounding noise a
/// projection leaves is not read as mobility. `expected_rank` is the rank the
/// task has away from singularities and conflicts (min(N, rows it
/// controls)); fewer kept directions set kSingular. (A row can vanish at a
/// singularity exactly as a row the task does not control, so the rank
/// expected cannot be read off the tensor.)
///
/// The result satisfies Lambda lambda_inv Lambda = Lambda exactly in exact
/// arithmetic (C^+ C C^+ = C^+), which is what makes the projectors built from
/// it idempotent at singularities too. Truncation is discontinuous where an
/// eigenvalue crosses the tolerance; see docs/design.md for why the projector
/// is not damped instead.
template <int D>
[[nodiscard]] TaskInertia<D> task_inertia(const Eigen::Matrix<double, D, D>& lambda_inv,
                                          const Eigen::Matrix<double, D, 1>& reference, int expected_rank,
                                          double tolerance = kRankTolerance) noexcept {
  static_assert(D == 3 || D == 6, "mobility tensors have 3 or 6 rows");
  TaskInertia<D> out;
  if (!lambda_inv.allFinite() || !reference.allFinite()) {
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  Eigen::Matrix<double, D, 1> s = Eigen::Matrix<double, D, 1>::Zero();
  for (int i = 0; i < D; ++i) {
    const int first = i - i % 3;
    const double block_max = reference.template segment<3>(first).maxCoeff();
    if (block_max > 0.0 && lambda_inv(i, i) > tolerance * block_max) {
      s[i] = 1.0 / std::sqrt(lambda_inv(i, i));
    }
  }
  Eigen::Matrix<double, D, D> C = s.asDiagonal() * lambda_inv * s.asDiagonal();
  C = (0.5 * (C + C.transpose())).eval();
  // The common case needs no eigen-decomposition: every eigenvalue of C is
  // at least 1 / trace(C^-1), so 1 / trace(C^-1) > tolerance proves that
  // none is truncated and C^+ = C^-1 (a C that is not positive definite,
  // e.g. with a dropped row, fails it).
  Eigen::Matrix<double, D, D> C_inv;
  if (linalg::smallest_eigenvalue_bound<D>(C, &C_inv) > tolerance) {
    out.lambda = s.asDiagonal() * C_inv * s.asDiagonal();
    out.rank = D;
    return out;  // rank D >= expected_rank
  }
  Eigen::Matrix<double, D, 1> values;
  Eigen::Matrix<double, D, D> vectors;
  if constexpr (D == 3) {
    // Fixed cost, as accurate as the iterative solver (bondc/linalg/symmetric_eigen3.h).
    const linalg::SymmetricEigen3 eig = linalg::symmetric_eigen3(C);
    values = eig.values;
    vectors = eig.vectors;
  } else {
    // rtcheck: allow(heap, exception) reason: Eigen's tridiagonalisation for D = 6 allocates only for temporaries above EIGEN_STACK_ALLOCATION_LIMIT (128 KiB) and throws only on size overflow; fixed D <= 6 never does (runtime_control_no_allocation_test)
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D, D>> eig(C);
    values = eig.eigenvalues();
    vectors = eig.eigenvectors();
  }
  Eigen::Matrix<double, D, 1> inverted = Eigen::Matrix<double, D, 1>::Zero();
  for (int k = 0; k < D; ++k) {
    if (values[k] > tolerance) {
      inverted[k] = 1.0 / values[k];
      ++out.rank;
    }
  }
  out.lambda = s.asDiagonal() * (vectors * inverted.asDiagonal() * vectors.transpose()) * s.asDiagonal();
  if (out.rank < expected_rank) {
    out.flags = Flag::kSingular;
  }
  return out;
}

/// task_inertia() of a tensor that is its own reference, expected to have
/// full rank D.
template <int D>
[[nodiscard]] TaskInertia<D> task_inertia(const Eigen::Matrix<double, D, D>& lambda_inv,
                                          double tolerance = kRankTolerance) noexcept {
  return task_inertia<D>(lambda_inv, lambda_inv.diagonal(), D, tolerance);
}

/// task_inertia() of the `rows` of a 6x6 mobility tensor: the other rows and
/// columns are ignored (a task that controls them not), and a three-row task
/// is inverted as its 3x3 block, which is the same generalised inverse (the
/// dropped rows have S_ii = 0) at a fraction of the cost of the 6x6
/// eigen-decomposition.
[[nodiscard]] inline TaskInertia<6> task_inertia(const Eigen::Matrix<double, 6, 6>& lambda_inv,
                                                 const Eigen::Matrix<double, 6, 1>& reference, TaskRows rows,
                                                 int expected_rank, double tolerance = kRankTolerance) noexcept {
  if (rows == TaskRows::kBoth) {
    return task_inertia<6>(lambda_inv, reference, expected_rank, tolerance);
  }
  const int first = rows == TaskRows::kTranslation ? 0 : 3;
  const TaskInertia<3> block = task_inertia<3>(Eigen::Matrix3d(lambda_inv.block<3, 3>(first, first)),
                                               Eigen::Vector3d(reference.segment<3>(first)), expected_rank, tolerance);
  TaskInertia<6> out;
  out.lambda.block<3, 3>(first, first) = block.lambda;
  out.rank = block.rank;
  out.flags = block.flags;
  return out;
}

#ifdef BONDC_PRECOMPILED_KERNELS
// Compiled once in bondc_runtime_kernels for the iiwa's sizes
// (precompiled_kernels.cpp; docs/design.md, "Precompiled kernels").
extern template TaskInertia<3> task_inertia<3>(const Eigen::Matrix<double, 3, 3>&, const Eigen::Matrix<double, 3, 1>&,
                                               int, double) noexcept;
extern template TaskInertia<6> task_inertia<6>(const Eigen::Matrix<double, 6, 6>&, const Eigen::Matrix<double, 6, 1>&,
                                               int, double) noexcept;
#endif

}  // namespace bondc::control
