#pragma once
/// @file
/// The translation unit that exports a generated controller through the C
/// interface of bondc/control/controller_abi.h: it includes the generated
/// header and gives BONDC_EXPORT_CONTROLLER what the class does not carry
/// (its name, its robot code's joint names and limits, and access to each
/// parameter by position). Compiled into a shared object by `bondc run`.

#include <string>

#include "codegen/controller_codegen.h"
#include "ir/graph.h"

namespace bondc::codegen {

/// The wrapper's C++ for controller `c` of `graph`, including `header_name`.
std::string controller_abi_wrapper(const ir::Graph& graph, const GeneratedController& c,
                                   const std::string& header_name);

}  // namespace bondc::codegen
