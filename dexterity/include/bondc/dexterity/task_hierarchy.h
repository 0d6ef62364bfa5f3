#pragma once
/// @file
/// Task hierarchies (sec. 3.3-3.4.2): consistent Jacobians J^{ic} and
/// consistent mobility tensors Lambda^{ic}(q)^-1 (eqs. 3.43-3.45), the
/// constrained task masses and inertias along their principal directions
/// (eqs. 3.21, 3.28) and the directions in conflict for the thresholds a
/// (eq. 3.22) and b (eq. 3.29).
///
/// The nullspace projector of each task is built from its consistent Jacobian
/// J^{jc} rather than from J^j (Sentis and Khatib 2005). For two tasks this is
/// exactly eqs. (3.18)-(3.20); for three or more it makes J^{ic} consistent
/// with every task above it, not only with the main task: J^{ic} M^-1 J^{kT}
/// = 0 for all k < i. With projectors of the plain J^j (the successive method
/// of eq. 3.42) a third task would still accelerate the second.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/dexterity/data.h"
#include "bondc/dexterity/rank.h"
#include "bondc/robot/robot_model.h"
#include "bondc/spatial/twist.h"

namespace bondc::dexterity {

/// Which rows of the frame's hybrid Jacobian a task controls.
enum class TaskParts { kTranslation, kRotation, kBoth };

/// One task: a frame, the parts of its motion it controls, and its priority.
struct Task {
  /// Name for reports.
  std::string name;
  /// Index of the task frame in model.frames().
  int frame = -1;
  /// Translation (rows v), rotation (rows w) or both.
  TaskParts parts = TaskParts::kBoth;
  /// 1 is the main task; larger numbers are subordinate. Distinct per task.
  int priority = 1;
};

/// A task hierarchy and its conflict thresholds.
struct TaskHierarchy {
  /// Tasks, highest priority first.
  std::vector<Task> tasks;
  /// Mass ratio a of eq. (3.22): a translational conflict when a constrained
  /// task mass exceeds a m^rob. Default 0.3 (appendix F).
  double a = 0.3;
  /// Eccentricity b of eq. (3.29): a rotational conflict when a constrained
  /// task inertia exceeds b times the smallest one. Default 1400 (table F.2).
  double b = 1400.0;
};

/// A constrained task mass or inertia along one principal direction.
struct PrincipalValue {
  /// Unit principal direction u_j (eigenvector of the consistent block).
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
  /// m_j^con (kg, eq. 3.21) or I_r^con (kg m^2, eq. 3.28); 0 when unbounded.
  double value = 0.0;
  /// The consistent block is degenerate along u: no motion of the task along
  /// it is consistent with the tasks above (or the robot is singular).
  bool unbounded = false;
  /// Eq. (3.22) or (3.29) holds along u (always when unbounded).
  bool conflict = false;
};

/// What the hierarchy analysis found for one task.
struct TaskResult {
  /// J^i: the task's rows of the frame's hybrid Jacobian (3 or 6 x n).
  Eigen::MatrixXd J;
  /// J^{ic} (eq. 3.44) of all six rows of the frame.
  Jacobian J_c;
  /// Lambda^{ic}(q)^-1 = J^{ic} M^-1 J^{ic T} (eq. 3.45).
  spatial::Matrix6 Lambda_c_inv = spatial::Matrix6::Zero();
  /// Lambda_p^{ic}(q)^-1, 1/kg.
  Eigen::Matrix3d Lambda_p_c_inv = Eigen::Matrix3d::Zero();
  /// Lambda_eps^{ic}(q)^-1, 1/(kg m^2).
  Eigen::Matrix3d Lambda_eps_c_inv = Eigen::Matrix3d::Zero();
  /// Constrained task masses (CTM) along the principal directions of
  /// Lambda_p^{ic}, largest mobility first.
  std::array<PrincipalValue, 3> masses;
  /// Constrained task inertias (CTI) along the principal directions of
  /// Lambda_eps^{ic}, largest mobility first.
  std::array<PrincipalValue, 3> inertias;
  /// I_min^con of eq. (3.29), kg m^2 (0 when every direction is unbounded).
  double I_min = 0.0;
  /// Rank of the task's consistent rows J^{ic} M^-1 J^{ic T}: singular() is a
  /// task conflict or a kinematic singularity.
  RankReport rank;
};

/// Analyses `hierarchy` at the configuration of the last mass_matrix() call
/// on `data` (URDF coordinates; Lambda^{ic} does not depend on them).
/// Results are in the order of hierarchy.tasks. `robot_mass` is m^rob (kg).
/// Precondition: data.M is positive definite and every task frame exists.
[[nodiscard]] std::vector<TaskResult> analyse_task_hierarchy(const robot::RobotModel& model,
                                                             const Data& data,
                                                             const TaskHierarchy& hierarchy,
                                                             double robot_mass,
                                                             double tolerance = kRankTolerance);

/// The rows of a 6-row matrix that `parts` selects (v: 0-2, w: 3-5).
[[nodiscard]] Eigen::MatrixXd task_rows(const Jacobian& J, TaskParts parts);

}  // namespace bondc::dexterity
