#pragma once
/// @file
/// The inverse of a symmetric positive definite matrix (a mass matrix M(q))
/// by Cholesky, the one M(q)^-1 generated controllers use.

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "bondc/control/precompiled_kernels.h"

namespace bondc::control {

/// M^-1 for a symmetric positive definite M (LLT, then N solves against the
/// identity). Fixed-size, no heap allocation, noexcept.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> spd_inverse(const Eigen::Matrix<double, N, N>& M) noexcept {
  // rtcheck: allow(heap, exception) reason: Eigen's LLT and triangular solves of a fixed-size matrix keep their temporaries on the stack and throw only on size overflow, which fixed sizes rule out (robot_controller_no_allocation_test)
  return Eigen::LLT<Eigen::Matrix<double, N, N>>(M).solve(Eigen::Matrix<double, N, N>::Identity());
}

#ifdef BONDC_PRECOMPILED_KERNELS
// Compiled once in bondc_runtime_kernels for BONDC_PRECOMPILED_KERNELS_DOF joints
// (precompiled_kernels.cpp; docs/design.md, "Precompiled kernels").
extern template Eigen::Matrix<double, BONDC_PRECOMPILED_KERNELS_DOF, BONDC_PRECOMPILED_KERNELS_DOF>
spd_inverse<BONDC_PRECOMPILED_KERNELS_DOF>(
    const Eigen::Matrix<double, BONDC_PRECOMPILED_KERNELS_DOF, BONDC_PRECOMPILED_KERNELS_DOF>&) noexcept;
#endif

}  // namespace bondc::control
