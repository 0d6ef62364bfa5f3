#pragma once
/// @file
/// The inverse of a symmetric positive definite matrix (a mass matrix M(q))
/// by Cholesky, the one M(q)^-1 generated controllers use: NaN entries
/// when M is not positive definite to working precision, which the kernels
/// that read M^-1 report as kNonFiniteInput.

#include <Eigen/Core>

#include "bondc/control/precompiled_kernels.h"
#include "bondc/linalg/cholesky.h"

namespace bondc::control {

/// M^-1 = L^-T L^-1 for a symmetric positive definite M = L L^T
/// (bondc/linalg/cholesky.h). Fixed-size, no heap allocation, noexcept.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> spd_inverse(const Eigen::Matrix<double, N, N>& M) noexcept {
  return linalg::spd_inverse<N>(M);
}

#ifdef BONDC_PRECOMPILED_KERNELS
// Compiled once in bondc_runtime_kernels for BONDC_PRECOMPILED_KERNELS_DOF joints
// (precompiled_kernels.cpp; docs/design.md, "Precompiled kernels").
extern template Eigen::Matrix<double, BONDC_PRECOMPILED_KERNELS_DOF, BONDC_PRECOMPILED_KERNELS_DOF>
spd_inverse<BONDC_PRECOMPILED_KERNELS_DOF>(
    const Eigen::Matrix<double, BONDC_PRECOMPILED_KERNELS_DOF, BONDC_PRECOMPILED_KERNELS_DOF>&) noexcept;
#endif

}  // namespace bondc::control
