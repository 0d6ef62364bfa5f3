#include "codegen/robot_embedding.h"

#include "bondc/robot/codegen.h"
#include "bondc/robot/robot_model.h"

namespace bondc::codegen {

EmbeddedRobot embed_robot(const ir::Robot& robot, const std::vector<std::string>& frames,
                          const std::string& cpp_namespace) {
  robot::CodegenOptions opts;
  opts.frames = frames;
  opts.gravity = {robot.gravity[0], robot.gravity[1], robot.gravity[2]};
  opts.cpp_namespace = cpp_namespace;
  opts.source_label = robot.model->source();
  opts.command_line = "part of the model above";
  robot::CodegenResult gen = robot::generate_robot_header(*robot.model, opts);
  if (!gen.error.empty()) return {{}, gen.error};
  std::string text = gen.header;
  if (auto k = text.find("#pragma once\n"); k != std::string::npos) text.erase(k, 13);
  return {"\n// Kinematics and dynamics of robot " + robot.name + ".\n" + text + "\n", {}};
}

}  // namespace bondc::codegen
