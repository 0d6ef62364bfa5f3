#pragma once
/// @file
/// The joint-coordinates file (`bondc analyze --joint-coords FILE`). One line
/// per joint whose coordinate differs from the URDF's; other joints keep
/// theta [rad] or d [m]:
///
///     # appendix A.2, set 3: two angles and one length
///     joint1: theta             [rad]
///     joint2: theta             [rad]
///     joint3: 1.0 * sin(theta)  [m]      # p3 = l3 sin(theta3), l3 = 1 m
///
/// Grammar (per line; '#' starts a comment; names that are not identifiers
/// go in double quotes):
///
///     line  = JOINT ':' expr '[' unit ']'
///     expr  = term { ('+' | '-') term }
///     term  = unary { ('*' | '/') unary }
///     unary = '-' unary | NUMBER | 'pi' | VAR | ('sin' | 'cos') '(' expr ')' | '(' expr ')'
///     unit  = 'rad' | 'deg' | 'm' | 'cm' | 'mm'
///
/// VAR is `theta` for a revolute joint and `d` for a prismatic one. Numbers
/// carry no units: the bracket states the unit of the coordinate p itself.
/// Errors are reported clang-style at file:line:col.

#include <optional>

#include "bondc/dexterity/joint_coordinates.h"
#include "bondc/robot/robot_model.h"
#include "support/diagnostics.h"
#include "support/source_manager.h"

namespace bondc::dexterity {

/// Parses the joint-coordinates file `file` for `model`; nullopt after
/// reporting errors to `diags`.
[[nodiscard]] std::optional<JointCoordinates> parse_joint_coordinates(const robot::RobotModel& model,
                                                                      const SourceManager& sources,
                                                                      FileId file,
                                                                      DiagnosticEngine& diags);

}  // namespace bondc::dexterity
