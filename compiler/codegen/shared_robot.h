#pragma once
/// @file
/// The robot code the generated controllers of one robot share: a header
/// bondc_robot_<robot>.h declaring the kinematics and dynamics of bondc-
/// robotgen's generator in namespace bondc::controllers::robots::<robot>
/// (not bondc-robotgen's default, so that a program may have both), and a source
/// bondc_robot_<robot>.cpp defining them (compiled once per program). The
/// text depends on the robot's URDF model only: every link frame has its
/// pose and Jacobians, and gravity is an argument of the dynamics, so two
/// controllers of one robot write the same files byte for byte.

#include <string>
#include <vector>

#include "bondc/robot/robot_model.h"
#include "codegen/generated_file.h"

namespace bondc::codegen {

struct SharedRobot {
  std::string cpp_namespace;        ///< bondc::controllers::robots::<robot>
  std::string header_name;          ///< bondc_robot_<robot>.h
  std::vector<GeneratedFile> files;  ///< the header and the source
  std::string error;                 ///< non-empty when generation failed
};

SharedRobot shared_robot(const robot::RobotModel& model);

}  // namespace bondc::codegen
