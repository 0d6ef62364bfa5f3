#pragma once
/// @file
/// The elements a robot declaration elaborates into (ir::Robot): the joint
/// 1-junction, the (q, p) storage pair, the joint damper and the frame MTFs,
/// with the units they fix on their ports.

#include <limits>
#include <memory>
#include <string>

#include "bondc/robot/robot_model.h"
#include "ir/graph.h"

namespace bondc::ir {

/// Declared properties of a robot, from its fields.
struct RobotSpec {
  std::string name;  ///< qualified
  std::shared_ptr<robot::RobotModel> model;
  std::array<double, 3> gravity{0.0, 0.0, -9.81};
  /// Factor on the URDF's viscous joint damping (0: no damper).
  double damping_scale = 1.0;
  std::vector<double> q0;  ///< initial coordinates (size dof); the robot starts at rest
  /// `torque_limit = F;`: generated controllers clamp their command to F
  /// times the URDF's effort limits; 0 when not declared (no clamping).
  double torque_limit = 0.0;
  /// `torque_rate_limit = R;` (N*m/s or N/s): the most a generated
  /// controller's command changes per second; infinite when not declared.
  double torque_rate_limit = std::numeric_limits<double>::infinity();
  /// Unit of each coordinate (size dof): urdf_coordinate_units() with the
  /// declared unit of each reparametrised joint.
  std::vector<Unit> coordinate_units;
  int instance = -1;
  SourceRange range, name_range;
};

/// The units of the URDF's joint coordinates: rad (dimensionless) for a
/// revolute joint, m for a prismatic one.
std::vector<Unit> urdf_coordinate_units(const robot::RobotModel& model);

/// Appends the robot's elements and internal bonds to `graph` and the
/// robot to graph.robots; returns its index. The joint 1-junction is named
/// after the robot, so a bond to the robot's name ends on it.
int add_robot(Graph& graph, RobotSpec spec);

/// Appends an MTF for frame `frame` of robot `robot` (a frame of its
/// model), bonded on p1 to `junction` (-1: the robot's joint junction; else
/// a 1-junction of projected joint torques, whose flow is the joint
/// velocities); returns the element, whose p2 is the frame's twist/wrench
/// port. `where` is the endpoint that asks.
int add_robot_frame(Graph& graph, int robot, const std::string& frame, SourceRange where, int junction = -1);


}  // namespace bondc::ir
