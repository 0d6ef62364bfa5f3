#pragma once
/// @file
/// Consistent Jacobians J^{ic} and consistent mobility tensors
/// Lambda^{ic}(q)^-1 of a task hierarchy (secs. 3.3 and 3.4.4, eqs. 3.18-3.20
/// and 3.43-3.45), the real-time counterpart of bondc/dexterity's
/// analyse_task_hierarchy() (the same mathematics, fixed-size).

#include <Eigen/Core>

#include "bondc/control/flags.h"
#include "bondc/control/precompiled_kernels.h"
#include "bondc/control/task_inertia.h"
#include "bondc/control/task_rows.h"

namespace bondc::control {

/// One task of the hierarchy as seen under the tasks above it.
template <int N>
struct ConsistentTask {
  /// J^{ic} = J^i P^T with P^T the product of the motion-side projectors of
  /// the tasks above (eq. 3.44 with consistent projectors, below), all six
  /// rows of the frame. Its transpose maps the task wrench to the torque that
  /// does not accelerate any task above: tau^{ic} = J^{icT} F^i (eq. 3.43).
  Eigen::Matrix<double, 6, N> J_c = Eigen::Matrix<double, 6, N>::Zero();
  /// Lambda^{ic}(q)^-1 = J^{ic} M^-1 J^{icT} (eq. 3.45). Its 3x3 blocks are
  /// the inputs of constrained_task_mass() and constrained_task_inertia().
  Eigen::Matrix<double, 6, 6> lambda_c_inv = Eigen::Matrix<double, 6, 6>::Zero();
  /// Lambda^i(q)^-1 = J^i M^-1 J^{iT}, the same task without the tasks above:
  /// the reference against which a consistent direction is unbounded.
  Eigen::Matrix<double, 6, 6> lambda_inv = Eigen::Matrix<double, 6, 6>::Zero();
  /// Rank of the task's controlled rows of Lambda^{ic}(q)^-1.
  int rank = 0;
  /// kSingular: a controlled direction of the task has no consistent motion
  /// (a task conflict or a kinematic singularity). kNonFiniteInput: the
  /// task was not added; J_c and the tensors are zero.
  Flags flags;
};

/// Builds the consistent Jacobians of tasks added in priority order.
///
/// The motion-side projector of task j is taken from its consistent rows,
/// I - Jbar^{jc} J^{jc} with Jbar^{jc} = M^-1 J^{jcT} Lambda^{jc} (Sentis and
/// Khatib 2005), and the projectors are multiplied in order. For two tasks
/// this is eqs. (3.18)-(3.20) exactly (J^{1c} = J^1). For three or more, the
/// product of projectors of the plain J^j printed in eq. (3.44) leaves a
/// third task that still accelerates the second; with consistent projectors
/// J^{ic} M^-1 J^{kT} = 0 for every k < i (see docs/design.md).
template <int N>
class ConsistentTaskHierarchy {
 public:
  /// Joint-space matrix.
  using Matrix = Eigen::Matrix<double, N, N>;
  /// A 6-row frame Jacobian (body or hybrid, one convention per hierarchy).
  using Jacobian = Eigen::Matrix<double, 6, N>;

  /// A hierarchy with no task yet for the inverse mass matrix `M_inv`.
  explicit ConsistentTaskHierarchy(const Matrix& M_inv, double tolerance = kRankTolerance) noexcept
      : M_inv_(M_inv), tolerance_(tolerance) {
    if (!M_inv.allFinite()) {
      M_inv_.setZero();
      flags_ = Flag::kNonFiniteInput;
    }
  }

  /// Adds the next task (lower priority than every task added before) with
  /// frame Jacobian `J`, of which it controls `rows`, and returns it as seen
  /// under the tasks above.
  [[nodiscard]] ConsistentTask<N> add(const Jacobian& J, TaskRows rows) noexcept;

  /// The product P of the torque-side projectors of the tasks added so far
  /// (N^1 N^{2c} ...): tau^{ic} = P J^{iT} F^i for the next task.
  [[nodiscard]] Matrix torque_projector() const noexcept {
    return pending_ ? Matrix((pending_motion_projector().lazyProduct(P_T_)).transpose()) : Matrix(P_T_.transpose());
  }

 private:
  static Eigen::Matrix<double, 6, 6> symmetric(const Eigen::Matrix<double, 6, 6>& A) noexcept {
    return 0.5 * (A + A.transpose());
  }

  // The last task's motion-side projector I - Jbar^{c} J^{c}_rows with
  // Jbar^{c} = M^-1 J^{cT}_rows Lambda^{c} (eq. 3.13): Lambda^{c} is zero
  // outside the task's rows, so a three-row task multiplies its 3 columns of
  // M^-1 J^{cT} and its 3 rows of J^{c} only.
  [[nodiscard]] Matrix pending_motion_projector() const noexcept {
    if (pending_rows_ == TaskRows::kBoth) {
      const Eigen::Matrix<double, N, 6> J_bar = pending_Y_.lazyProduct(pending_lambda_);
      return Matrix::Identity() - Matrix(J_bar.lazyProduct(pending_J_c_));
    }
    const int k = pending_rows_ == TaskRows::kTranslation ? 0 : 3;
    const Eigen::Matrix<double, N, 3> J_bar =
        pending_Y_.template middleCols<3>(k).lazyProduct(pending_lambda_.template block<3, 3>(k, k));
    return Matrix::Identity() - Matrix(J_bar.lazyProduct(pending_J_c_.template middleRows<3>(k)));
  }

  void apply_pending() noexcept {
    if (!pending_) {
      return;
    }
    P_T_ = pending_motion_projector().lazyProduct(P_T_).eval();  // eq. (3.15)^T
    P_T_is_identity_ = false;
    pending_ = false;
  }

  Matrix M_inv_;
  Matrix P_T_ = Matrix::Identity();  // motion side: P^T = ... (I - Jbar^{2c} J^{2c})(I - Jbar^1 J^1)
  bool P_T_is_identity_ = true;
  // The last task, whose projector is not yet multiplied into P_T_: its
  // rows, J^{c}, M^-1 J^{cT} and Lambda^{c}.
  TaskRows pending_rows_ = TaskRows::kBoth;
  Jacobian pending_J_c_ = Jacobian::Zero();
  Eigen::Matrix<double, N, 6> pending_Y_ = Eigen::Matrix<double, N, 6>::Zero();
  Eigen::Matrix<double, 6, 6> pending_lambda_ = Eigen::Matrix<double, 6, 6>::Zero();
  bool pending_ = false;
  double tolerance_;
  Flags flags_;
};

// Defined outside the class, so that an explicit instantiation declaration
// (BONDC_PRECOMPILED_KERNELS, or a generated bondc_kernels_<n>.h) keeps a
// file that adds tasks from instantiating it (in-class member functions are
// inline and instantiated wherever they are used).
template <int N>
ConsistentTask<N> ConsistentTaskHierarchy<N>::add(const Jacobian& J, TaskRows rows) noexcept {
  ConsistentTask<N> out;
  if (flags_.has(Flag::kNonFiniteInput) || !J.allFinite()) {
    out.flags = Flag::kNonFiniteInput;
    return out;
  }
  apply_pending();
  // The products are small enough for coefficient-wise evaluation, which
  // costs less than the blocked GEMM path Eigen takes from 20 rows +
  // columns + depth on (6x7 times 7x7). M^-1 is symmetric, so each tensor
  // J M^-1 J^T is J (M^-1 J^T), and M^-1 J^{cT} serves the projector too.
  const bool first = P_T_is_identity_;
  out.J_c = first ? J : Jacobian(J.lazyProduct(P_T_));  // eq. (3.44)
  const Eigen::Matrix<double, N, 6> Y = M_inv_.lazyProduct(J.transpose());
  out.lambda_inv = symmetric(J.lazyProduct(Y));
  const Eigen::Matrix<double, N, 6> Y_c = first ? Y : Eigen::Matrix<double, N, 6>(M_inv_.lazyProduct(out.J_c.transpose()));
  out.lambda_c_inv = first ? out.lambda_inv : symmetric(out.J_c.lazyProduct(Y_c));  // eq. (3.45)
  // The task's own rows: task_inertia() reads lambda_c_inv's block of them,
  // against the diagonal of the unconstrained tensor on those rows.
  const int expected = task_dimension(rows) < N ? task_dimension(rows) : N;
  const TaskInertia<6> inertia =
      task_inertia(out.lambda_c_inv, Eigen::Matrix<double, 6, 1>(out.lambda_inv.diagonal()), rows, expected, tolerance_);
  out.rank = inertia.rank;
  out.flags = inertia.flags;
  // This task's projector is formed when a task below needs it (the last
  // task's never is).
  pending_rows_ = rows;
  pending_J_c_ = out.J_c;
  pending_Y_ = Y_c;
  pending_lambda_ = inertia.lambda;
  pending_ = true;
  return out;
}

#ifdef BONDC_PRECOMPILED_KERNELS
// Compiled once in bondc_runtime_kernels for BONDC_PRECOMPILED_KERNELS_DOF joints
// (precompiled_kernels.cpp; docs/design.md, "Precompiled kernels").
extern template class ConsistentTaskHierarchy<BONDC_PRECOMPILED_KERNELS_DOF>;
#endif

}  // namespace bondc::control
