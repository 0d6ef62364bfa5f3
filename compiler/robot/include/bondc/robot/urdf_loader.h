#pragma once
/// @file
/// Loading a RobotModel from a URDF file. Errors are values: a failed load
/// returns one message naming the file and the offending element.

#include <optional>
#include <string>

#include "bondc/robot/robot_model.h"

namespace bondc::robot {

/// The outcome of load_urdf(): a model, or an error message of the form
/// `FILE: error: WHAT` (no trailing newline).
struct UrdfLoadResult {
  /// The model when loading succeeded.
  std::optional<RobotModel> model;
  /// The error message when it failed; empty on success.
  std::string error;

  /// True when a model was loaded.
  [[nodiscard]] explicit operator bool() const noexcept { return model.has_value(); }
};

/// Reads the URDF at `path` with urdfdom. Revolute, continuous (as revolute
/// without limits) and prismatic joints become model joints; fixed joints are
/// merged into their parent body (inertia composed, placement folded into the
/// child joints and frames). Every link becomes a frame of the same name.
/// Floating, planar and unknown joint types, a missing file, malformed XML and
/// a zero joint axis are reported as errors. `path` is used verbatim in
/// messages.
[[nodiscard]] UrdfLoadResult load_urdf(const std::string& path);

/// As load_urdf() but from XML text; `display_name` stands for the file name in
/// messages.
[[nodiscard]] UrdfLoadResult load_urdf_string(const std::string& xml,
                                              const std::string& display_name);

}  // namespace bondc::robot
