#pragma once
/// @file
/// Everything `bondc analyze` reports for one configuration, computed in one
/// call: pose, Jacobians, M(q), J J^T, the mobility tensor and its blocks, the
/// reflected mass along a direction and the task hierarchy.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/dexterity/data.h"
#include "bondc/dexterity/joint_coordinates.h"
#include "bondc/dexterity/mobility.h"
#include "bondc/dexterity/rank.h"
#include "bondc/dexterity/task_hierarchy.h"
#include "bondc/robot/robot_model.h"
#include "bondc/spatial/se3.h"

namespace bondc::dexterity {

/// What to analyse besides the frame.
struct AnalysisOptions {
  /// Direction u (world axes) for the reflected mass m_u of eq. (2.27).
  std::optional<Eigen::Vector3d> direction;
  /// Tasks for the hierarchy analysis, if any.
  const TaskHierarchy* hierarchy = nullptr;
  /// Threshold of the rank tests (see rank.h).
  double tolerance = kRankTolerance;
};

/// The quantities at one configuration. Joint-space quantities are in the
/// chosen joint coordinates; Lambda^-1 and everything derived from it does
/// not depend on them.
struct ConfigurationAnalysis {
  /// The configuration in URDF coordinates (rad, m).
  Eigen::VectorXd q;
  /// The configuration in the chosen coordinates, and the chain rule.
  ChartValues coordinates;
  /// world_H_frame.
  spatial::SE3 world_H_frame;
  /// Hybrid Jacobian J_H of the frame (eq. 2.6), chosen coordinates.
  Jacobian J_hybrid;
  /// Body Jacobian J_b of the frame (eq. 3.2), chosen coordinates.
  Jacobian J_body;
  /// M(q) in the chosen coordinates.
  Eigen::MatrixXd M;
  /// J_H J_H^T (eq. 2.12), chosen coordinates: meaningless when their units
  /// are mixed (appendix A.2).
  spatial::Matrix6 JJt = spatial::Matrix6::Zero();
  /// Lambda^-1 of the hybrid Jacobian, its blocks, ellipsoids and rank.
  Mobility mobility;
  /// m_u along options.direction.
  std::optional<ReflectedMass> m_u;
  /// The task hierarchy, in priority order.
  std::vector<TaskResult> tasks;
};

/// The outcome of analyse_configuration(): the analysis or why there is none.
struct AnalysisOutcome {
  /// The analysis when `error` is empty.
  std::optional<ConfigurationAnalysis> analysis;
  /// Why the configuration cannot be analysed (a singular joint chart, a mass
  /// matrix that is not positive definite).
  std::string error;
  /// Where the cause was written (the joint's chart), if in a file.
  SourceRange where;
};

/// Analyses `frame` at `q` (URDF coordinates; q.size() == model.dof()).
[[nodiscard]] AnalysisOutcome analyse_configuration(const robot::RobotModel& model, Data& data,
                                                    const robot::Frame& frame,
                                                    const JointCoordinates& coordinates,
                                                    const Eigen::VectorXd& q,
                                                    const AnalysisOptions& options);

}  // namespace bondc::dexterity
