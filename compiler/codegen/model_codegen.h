#pragma once
/// @file
/// C++ generation for one model: a header with a class (Params with the
/// model's defaults and units, fixed-size Eigen state, the equations as
/// noexcept member functions) and a source with their bodies and the C table
/// of runtime/include/bondc/sim/model_abi.h. Expressions share common
/// subexpressions (codegen/cpp_expr_writer.h).

#include <string>

#include "equations/equations.h"
#include "ir/graph.h"

namespace bondc::codegen {

struct ModelCodegenOptions {
  /// File stem of the outputs ("mass_spring_damper" -> .h and .cpp).
  std::string stem;
  /// How the banner names the model file.
  std::string source_label;
  /// The command that regenerates the files, for the banner.
  std::string command_line;
  /// C++ namespace of the class.
  std::string cpp_namespace = "bondc::models";
};

struct GeneratedModel {
  std::string class_name;
  std::string header;  ///< <stem>.h
  std::string source;  ///< <stem>.cpp
  std::string error;   ///< non-empty when generation failed
};

GeneratedModel generate_model(const ir::Graph& graph, const equations::Equations& eq,
                              const ModelCodegenOptions& options);

/// The C entry point of a generated model: `bondc_model_<class name>`.
std::string abi_function_name(const std::string& class_name);

}  // namespace bondc::codegen
