#pragma once
/// @file
/// A robot's generated kinematics and dynamics (bondc-robotgen's generator)
/// embedded in a generated plant model, in a namespace of its own, with the
/// frames the model's bonds use and the model's gravity. (Controllers share
/// their robot's code instead: shared_robot.h.)

#include <string>
#include <vector>

#include "ir/graph.h"

namespace bondc::codegen {

struct EmbeddedRobot {
  std::string code;   ///< the header text without `#pragma once`
  std::string error;  ///< non-empty when generation failed
};

EmbeddedRobot embed_robot(const ir::Robot& robot, const std::vector<std::string>& frames,
                          const std::string& cpp_namespace);

}  // namespace bondc::codegen
