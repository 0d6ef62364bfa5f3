#pragma once
/// @file
/// The tasks file (`bondc analyze --tasks FILE`): a task hierarchy and its
/// conflict thresholds.
///
///     # sec. 3.5.2: end-effector position, elbow position, end-effector orientation
///     a = 0.3      # mass ratio, eq. (3.22)
///     b = 1400     # eccentricity, eq. (3.29)
///     task ee     frame=iiwa_link_ee  parts=translation  priority=1
///     task elbow  frame=iiwa_link_4   parts=translation  priority=2
///     task orient frame=iiwa_link_ee  parts=rotation     priority=3
///
/// Each `task NAME` takes `frame=` (a link or frame of the robot, required),
/// `priority=` (a positive integer, distinct per task, 1 the main task,
/// required) and `parts=` (translation, rotation or both; default both).
/// `a` must be positive and `b` greater than 1. Errors are reported
/// clang-style at file:line:col.

#include <optional>

#include "bondc/dexterity/task_hierarchy.h"
#include "bondc/robot/robot_model.h"
#include "support/diagnostics.h"
#include "support/source_manager.h"

namespace bondc::dexterity {

/// Parses the tasks file `file` for `model`: tasks sorted by priority, or
/// nullopt after reporting errors to `diags`.
[[nodiscard]] std::optional<TaskHierarchy> parse_tasks(const robot::RobotModel& model,
                                                       const SourceManager& sources, FileId file,
                                                       DiagnosticEngine& diags);

}  // namespace bondc::dexterity
