#pragma once
/// @file
/// Nullspace projection with successive projectors (sec. 3.2.2, eqs.
/// 3.13-3.17 and 3.42), and the dynamically decoupled ("hat") task torques of
/// sec. 3.5.

#include <array>
#include <cstddef>

#include <Eigen/Core>

#include "bondc/control/flags.h"
#include "bondc/control/precompiled_kernels.h"
#include "bondc/control/task_inertia.h"
#include "bondc/control/task_rows.h"

namespace bondc::control {

/// A task's projector onto the torques that produce no task wrench.
template <int N>
struct NullspaceProjector {
  /// N = I - J^T Jbar^T (eq. 3.15), acting on joint torques: tau^np =
  /// tau^1 + N tau^2 (eq. 3.16).
  Eigen::Matrix<double, N, N> N_tau = Eigen::Matrix<double, N, N>::Identity();
  /// Jbar = W^-1 J^T Lambda (eq. 3.13, with W = M for the dynamically
  /// consistent inverse).
  Eigen::Matrix<double, N, 6> J_bar = Eigen::Matrix<double, N, 6>::Zero();
  /// Lambda = (J W^-1 J^T)^+ (task_inertia.h); with W = M, the task inertia
  /// the decoupled torques use.
  Eigen::Matrix<double, 6, 6> lambda = Eigen::Matrix<double, 6, 6>::Zero();
  /// Number of task directions projected out.
  int rank = 0;
  /// kSingular: a task direction was truncated (the projector then leaves
  /// that direction to the lower-priority torques). kNonFiniteInput: N is the
  /// identity (nothing is projected), J_bar and lambda are zero.
  Flags flags;
};

/// The projector of eq. (3.15) for the `rows` of the task Jacobian `J`
/// (6 x N; the other rows are set to zero, see task_rows.h) under the metric whose
/// inverse is `W_inv`: M(q)^-1 gives the dynamically consistent projector of
/// the dissertation (Khatib 1987), for which J M^-1 N = 0: no torque it
/// passes accelerates the task. The identity gives the kinematic one (J's
/// Moore-Penrose inverse), N = N^T, which passes no torque along J's rows
/// but does accelerate the task through M^-1.
///
/// N is idempotent (N N = N) for every J, singular or not, because Lambda is
/// a truncated generalised inverse (task_inertia.h), not a clamped or damped
/// one.
template <int N>
[[nodiscard]] NullspaceProjector<N> nullspace_projector(const Eigen::Matrix<double, 6, N>& J_frame,
                                                        const Eigen::Matrix<double, N, N>& W_inv,
                                                        TaskRows rows = TaskRows::kBoth,
                                                        double tolerance = kRankTolerance) noexcept {
  NullspaceProjector<N> out;
  if (!J_frame.allFinite() || !W_inv.allFinite()) {
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  const Eigen::Matrix<double, 6, N> J = task_rows<N>(J_frame, rows);
  const Eigen::Matrix<double, N, 6> WJt = W_inv * J.transpose();
  const Eigen::Matrix<double, 6, 6> lambda_inv = 0.5 * (J * WJt + (J * WJt).transpose());
  const int expected = task_dimension(rows) < N ? task_dimension(rows) : N;
  const TaskInertia<6> inertia = task_inertia(lambda_inv, lambda_inv.diagonal(), rows, expected, tolerance);
  out.lambda = inertia.lambda;
  out.rank = inertia.rank;
  out.flags = inertia.flags;
  out.J_bar = WJt * inertia.lambda;                                        // eq. (3.13)
  out.N_tau = Eigen::Matrix<double, N, N>::Identity() - J.transpose() * out.J_bar.transpose();  // eq. (3.15)
  return out;
}

/// The plain task torque J^T F (eq. 3.10, first term).
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, 1> task_torque(const Eigen::Matrix<double, 6, N>& J,
                                                      const Eigen::Matrix<double, 6, 1>& F) noexcept {
  return J.transpose() * F;
}

/// The decoupled ("hat") task torque J^T Lambda F of sec. 3.5 (Khatib's
/// non-linear dynamic decoupling, F^ = Lambda(q) F), with the task inertia of
/// a dynamically consistent projector (built with W_inv = M^-1). F is then a
/// wrench per unit of task inertia (an acceleration-level command).
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, 1> decoupled_task_torque(const Eigen::Matrix<double, 6, N>& J,
                                                                const NullspaceProjector<N>& projector,
                                                                const Eigen::Matrix<double, 6, 1>& F) noexcept {
  return J.transpose() * (projector.lambda * F);
}

/// The successive composition of eq. (3.42):
/// tau^1 + N^1 (tau^2 + N^2 (tau^3 + ... + N^{T-1} tau^T)), highest priority
/// first; `projectors[i]` is the projector of task i (the last task's is not
/// used). A torque passed through N^1 never accelerates task 1 (with
/// dynamically consistent projectors), but task 3's torque through N^1 N^2
/// may still accelerate task 2: the priority is soft (sec. 3.2.2).
template <int N, std::size_t T>
[[nodiscard]] Eigen::Matrix<double, N, 1> successive_projection(
    const std::array<Eigen::Matrix<double, N, 1>, T>& torques,
    const std::array<NullspaceProjector<N>, T>& projectors) noexcept {
  static_assert(T >= 1, "at least one task");
  Eigen::Matrix<double, N, 1> acc = torques[T - 1];
  for (std::size_t k = T - 1; k-- > 0;) {
    acc = torques[k] + projectors[k].N_tau * acc;
  }
  return acc;
}

#ifdef BONDC_PRECOMPILED_KERNELS
// Compiled once in bondc_runtime_kernels for BONDC_PRECOMPILED_KERNELS_DOF joints
// (precompiled_kernels.cpp; docs/design.md, "Precompiled kernels").
extern template NullspaceProjector<BONDC_PRECOMPILED_KERNELS_DOF> nullspace_projector<BONDC_PRECOMPILED_KERNELS_DOF>(
    const Eigen::Matrix<double, 6, BONDC_PRECOMPILED_KERNELS_DOF>&,
    const Eigen::Matrix<double, BONDC_PRECOMPILED_KERNELS_DOF, BONDC_PRECOMPILED_KERNELS_DOF>&, TaskRows, double) noexcept;
#endif

}  // namespace bondc::control
