#pragma once
/// @file
/// Joint trajectories for `bondc analyze --trajectory FILE`: CSV with one row
/// per sample, `time, q_1, ..., q_n` (s, then URDF coordinates in rad or m),
/// times strictly increasing. An optional first row of column names is
/// skipped. Errors are reported clang-style at file:line:col.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "bondc/robot/robot_model.h"
#include "support/diagnostics.h"
#include "support/source_manager.h"

namespace bondc::dexterity {

/// One sample of a joint trajectory.
struct TrajectorySample {
  /// Time, s.
  double time = 0.0;
  /// Configuration, URDF coordinates.
  Eigen::VectorXd q;
};

/// Reads the trajectory in `file` for `model`; nullopt after reporting
/// errors to `diags`.
[[nodiscard]] std::optional<std::vector<TrajectorySample>> parse_trajectory(
    const robot::RobotModel& model, const SourceManager& sources, FileId file, DiagnosticEngine& diags);

}  // namespace bondc::dexterity
