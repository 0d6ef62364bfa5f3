#pragma once
/// @file
/// Loading a RobotModel from a URDF file. Errors are values: a failed load
/// returns one message naming the file and the offending element.

#include <optional>
#include <string>

#include "bondc/robot/robot_model.h"

namespace bondc::robot {

/// The outcome of load_urdf(): a model, or an error message of the form
/// `FILE:LINE:COLUMN: error: WHAT` (`FILE: error: WHAT` when the problem has
/// no place in the file; no trailing newline).
struct UrdfLoadResult {
  /// The model when loading succeeded.
  std::optional<RobotModel> model;
  /// The error message when it failed; empty on success.
  std::string error;
  /// The 1-based line and column of the offending element; 0 when unknown.
  int line = 0;
  int column = 0;

  /// True when a model was loaded.
  [[nodiscard]] explicit operator bool() const noexcept { return model.has_value(); }
};

/// Reads the URDF at `path` (a regular file of at most 64 MiB) with urdfdom.
/// Revolute, continuous (as revolute without limits) and prismatic joints
/// become model joints; fixed joints are merged into their parent body
/// (inertia composed, placement folded into the child joints and frames).
/// Every link becomes a frame of the same name. Errors: a file that cannot be
/// read, malformed XML, floating, planar and unknown joint types, mimic
/// joints, a zero joint axis, links and joints that do not form one tree
/// (duplicate names, undefined links, a link with two parent joints, a cycle,
/// several roots), a number that is not finite, and a link inertia that is no
/// rigid body's (Inertia::physical_problem()). `path` is used verbatim in
/// messages.
[[nodiscard]] UrdfLoadResult load_urdf(const std::string& path);

/// As load_urdf() but from XML text; `display_name` stands for the file name in
/// messages.
[[nodiscard]] UrdfLoadResult load_urdf_string(const std::string& xml,
                                              const std::string& display_name);

}  // namespace bondc::robot
