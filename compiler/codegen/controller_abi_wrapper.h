#pragma once
/// @file
/// The translation unit that exports a generated controller through the C
/// interface of bondc/control/controller_abi.h: it includes the generated
/// header and gives BONDC_EXPORT_CONTROLLER what the class does not carry
/// (its name, its robot code's joint names and limits, and access to each
/// parameter by position). Compiled into a shared object by `bondc run`,
/// or (`bondc generate --registry-entry`) into a program's registry.

#include <string>

#include "codegen/controller_codegen.h"
#include "ir/graph.h"

namespace bondc::codegen {

/// What a registry entry (BONDC_REGISTER_CONTROLLER) records of the model.
struct RegistryEntry {
  std::string variable;      ///< the entry's name, bondc_registered_<stem>
  std::string source_label;  ///< the model file as `bondc generate` named it
  std::string top;           ///< its --top, or empty
  std::string code_hash;     ///< driver/model_cache.h's code_hash() of the generated files
};

/// The wrapper's C++ for controller `c` of `graph`, including `header_name`:
/// the shared object's entry point, or, with `entry`, a registry entry.
std::string controller_abi_wrapper(const ir::Graph& graph, const GeneratedController& c,
                                   const std::string& header_name, const RegistryEntry* entry = nullptr);

}  // namespace bondc::codegen
