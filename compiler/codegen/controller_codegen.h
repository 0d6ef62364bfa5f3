#pragma once
/// @file
/// C++ generation for a controller model: a model with one robot whose
/// other elements (controller elements, springs, dampers, sources) form the
/// controller. The robot's storage and damper are the plant: the measured
/// (q, q') replace its states, and the controller's command is the torque
/// the other elements apply at the robot's joint port
/// (equations::RobotTerms::applied_torque).
///
/// The output is a header with a plain class that depends only on Eigen
/// and bondc's runtime headers, and a source defining its step(): Params (every parameter, with the model's
/// defaults and units), `step(t, q, qd, tau, telemetry*)` (noexcept, fixed-
/// size Eigen, no heap allocation, no I/O), and Telemetry (the energy of
/// every storage element, the storage S and its rate, the supplied power
/// and the kernels' flags). step() evaluates the robot's kinematics and
/// dynamics, then each controller element's kernel, then the bond graph in
/// causal order (Equations::program), one bond variable per line.

#include <string>
#include <vector>

#include "codegen/generated_file.h"
#include "equations/equations.h"
#include "ir/graph.h"

namespace bondc::codegen {

struct ControllerCodegenOptions {
  std::string source_label;  ///< how the banner names the model file
  std::string command_line;  ///< the command that regenerates the file
  std::string stem;          ///< the file names' stem, <stem>.h and <stem>.cpp
  std::string cpp_namespace = "bondc::controllers";
};

struct GeneratedController {
  std::string class_name;
  std::string qualified_name;   ///< with the namespace
  std::string robot_namespace;  ///< of the robot code the class calls (kJointNames, ...)
  std::string robot_header;     ///< the shared file that declares it (bondc_robot_<robot>.h)
  std::vector<std::string> telemetry_names;  ///< the Telemetry's fields, in order
  std::string header;  ///< <stem>.h: the class, step() declared
  std::string source;  ///< <stem>.cpp: step() defined
  /// The files the source includes besides the runtime's: the robot's header
  /// and source (shared_robot.h) and, when the controller uses them, the
  /// kernels for its joint count (kernel_files.h). Their text does not
  /// depend on the controller.
  std::vector<GeneratedFile> shared_files;
  std::string error;  ///< non-empty when the model is no controller this version generates
};

/// The options `bondc generate INPUT [--top TOP] -o DIR` generates with
/// (without the output directory, so that a copy generated elsewhere is
/// byte-identical): the staleness test and the controller registry's check
/// regenerate with them.
ControllerCodegenOptions generate_command_options(const std::string& input, const std::string& top);

/// True when the model has controller elements (ir::ControllerKind).
bool is_controller_model(const ir::Graph& graph);

GeneratedController generate_controller(const ir::Graph& graph, const equations::Equations& eq,
                                        const ControllerCodegenOptions& options);

}  // namespace bondc::codegen
