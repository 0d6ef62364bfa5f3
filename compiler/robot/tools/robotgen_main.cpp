// bondc-robotgen: generates the specialised kinematics/dynamics header of a
// robot from its URDF. Usage:
//   bondc-robotgen URDF -o HEADER [--frame NAME[=LINK[@x,y,z[,roll,pitch,yaw]]]]...
//                  [--gravity gx,gy,gz] [--namespace NS]

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/robot/codegen.h"
#include "bondc/robot/urdf_loader.h"

namespace {

constexpr const char* kUsage =
    "usage: bondc-robotgen URDF -o HEADER [--frame NAME[=LINK[@x,y,z[,roll,pitch,yaw]]]]...\n"
    "                      [--gravity gx,gy,gz] [--namespace NS]\n";

bool parse_numbers(const std::string& text, std::vector<double>& out) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size()) {
      return false;
    }
    out.push_back(v);
  }
  return true;
}

int fail(const std::string& message) {
  std::cerr << message << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf_path;
  std::string output;
  std::vector<std::string> frame_specs;
  bondc::robot::CodegenOptions options;
  std::string command = "bondc-robotgen";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if ((arg == "-o" || arg == "--frame" || arg == "--gravity" || arg == "--namespace") &&
        !has_value) {
      return fail(std::string("bondc-robotgen: error: ") + arg + " needs a value\n" + kUsage);
    }
    if (arg == "-o") {
      output = argv[++i];
    } else if (arg == "--frame") {
      frame_specs.emplace_back(argv[++i]);
      command += " --frame " + frame_specs.back();
    } else if (arg == "--gravity") {
      std::vector<double> g;
      const std::string text = argv[++i];
      if (!parse_numbers(text, g) || g.size() != 3) {
        return fail("bondc-robotgen: error: --gravity expects gx,gy,gz, got '" + text + "'");
      }
      options.gravity = Eigen::Vector3d(g[0], g[1], g[2]);
      command += " --gravity " + text;
    } else if (arg == "--namespace") {
      options.cpp_namespace = argv[++i];
      command += " --namespace " + options.cpp_namespace;
    } else if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (!arg.empty() && arg[0] == '-') {
      return fail("bondc-robotgen: error: unknown option '" + arg + "'\n" + kUsage);
    } else if (urdf_path.empty()) {
      urdf_path = arg;
    } else {
      return fail("bondc-robotgen: error: more than one URDF given\n" + std::string(kUsage));
    }
  }
  if (urdf_path.empty() || output.empty()) {
    return fail(std::string("bondc-robotgen: error: need a URDF and -o HEADER\n") + kUsage);
  }
  bondc::robot::UrdfLoadResult loaded = bondc::robot::load_urdf(urdf_path);
  if (!loaded) {
    return fail(loaded.error);
  }
  bondc::robot::RobotModel& model = *loaded.model;
  for (const std::string& spec : frame_specs) {
    const std::size_t eq = spec.find('=');
    if (eq == std::string::npos) {
      options.frames.push_back(spec);
      continue;
    }
    // NAME=LINK[@x,y,z[,roll,pitch,yaw]]: a frame at a fixed offset (URDF rpy
    // convention, SE3::from_xyz_rpy).
    const std::string name = spec.substr(0, eq);
    const std::string rest = spec.substr(eq + 1);
    const std::size_t at = rest.find('@');
    const std::string link = rest.substr(0, at);
    bondc::spatial::SE3 offset;
    if (at != std::string::npos) {
      std::vector<double> v;
      if (!parse_numbers(rest.substr(at + 1), v) || (v.size() != 3 && v.size() != 6)) {
        return fail("bondc-robotgen: error: frame offset in '" + spec +
                    "' must be x,y,z or x,y,z,roll,pitch,yaw");
      }
      v.resize(6, 0.0);  // x,y,z alone: no rotation
      offset = bondc::spatial::SE3::from_xyz_rpy({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
    }
    if (std::string err = model.add_frame(name, link, offset); !err.empty()) {
      return fail(err);
    }
    options.frames.push_back(name);
  }
  options.source_label = urdf_path;
  // The output path is left out so that regenerating elsewhere (the
  // up-to-date test) gives the same text.
  options.command_line = command + " " + urdf_path + " -o HEADER";
  const bondc::robot::CodegenResult result = bondc::robot::generate_robot_header(model, options);
  if (!result.error.empty()) {
    return fail(result.error);
  }
  std::ofstream out(output, std::ios::binary);
  out << result.header;
  if (!out) {
    return fail("bondc-robotgen: error: cannot write '" + output + "'");
  }
  return 0;
}
