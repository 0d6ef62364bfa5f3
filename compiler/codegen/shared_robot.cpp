#include "codegen/shared_robot.h"

#include <filesystem>

#include "bondc/robot/codegen.h"

namespace bondc::codegen {

SharedRobot shared_robot(const robot::RobotModel& model) {
  SharedRobot out;
  const std::string id = robot::cpp_identifier(model.name());
  out.cpp_namespace = "bondc::controllers::robots::" + id;
  out.header_name = "bondc_robot_" + id + ".h";
  robot::CodegenOptions opts;
  // Every link, not only the frames of the controller asking: the files do
  // not depend on the controller (the controller computes a frame at an
  // offset from its link, robot::Frame::link).
  for (const robot::Frame& f : model.frames())
    if (f.is_link) opts.frames.push_back(f.name);
  opts.gravity_argument = true;
  opts.cpp_namespace = out.cpp_namespace;
  opts.out_of_line_header_name = out.header_name;
  // The URDF's file name only: controllers in different directories name
  // the same URDF by different relative paths.
  opts.source_label = std::filesystem::path(model.source()).filename().string();
  opts.command_line = "bondc generate CONTROLLER.bg -o DIR (any controller of this robot)";
  robot::CodegenResult gen = robot::generate_robot_header(model, opts);
  if (!gen.error.empty()) {
    out.error = gen.error;
    return out;
  }
  out.files.push_back({out.header_name, std::move(gen.header)});
  out.files.push_back({"bondc_robot_" + id + ".cpp", std::move(gen.source)});
  return out;
}

}  // namespace bondc::codegen
