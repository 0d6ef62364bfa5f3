#pragma once
/// @file
/// Which rows of a 6-row frame Jacobian a task controls.

#include <Eigen/Core>

namespace bondc::control {

/// The motion a task controls: the translation of its frame (rows v, 0-2),
/// its rotation (rows w, 3-5) or both.
enum class TaskRows { kTranslation, kRotation, kBoth };

/// The number of rows a task controls: 3 or 6.
[[nodiscard]] constexpr int task_dimension(TaskRows rows) noexcept { return rows == TaskRows::kBoth ? 6 : 3; }

/// `J` with the rows the task does not control set to zero. Fixed-size
/// kernels keep every task at six rows; a zero row is a direction the task
/// neither moves nor projects out (its mobility is 0 and the generalised
/// inverses of task_inertia.h drop it).
template <int N>
[[nodiscard]] Eigen::Matrix<double, 6, N> task_rows(const Eigen::Matrix<double, 6, N>& J,
                                                    TaskRows rows) noexcept {
  Eigen::Matrix<double, 6, N> out = J;
  if (rows == TaskRows::kTranslation) {
    out.template bottomRows<3>().setZero();
  } else if (rows == TaskRows::kRotation) {
    out.template topRows<3>().setZero();
  }
  return out;
}

}  // namespace bondc::control
