#include "codegen/controller_abi_wrapper.h"

#include <sstream>

#include "symbolic/symbols.h"

namespace bondc::codegen {

std::string controller_abi_wrapper(const ir::Graph& graph, const GeneratedController& c,
                                   const std::string& header_name, const RegistryEntry* entry) {
  // A registry's entries share a program: each descriptor in a namespace of its own.
  const std::string ns = entry ? "bondc::controllers::" + entry->variable : "";
  std::ostringstream s;
  s << "// The C interface of " << c.qualified_name << " (bondc/control/controller_abi.h).\n"
    << "#include \"" << header_name << "\"\n"
    // The robot code the descriptor names (the class's header does not include it).
    << "#include \"" << c.robot_header << "\"\n"
    << "#include \"bondc/control/controller_abi_export.h\"\n\n"
    << "namespace " << ns << (ns.empty() ? "" : " ") << "{\n\n"
    << "struct Descriptor {\n"
    << "  using Params = " << c.qualified_name << "::Params;\n"
    << "  static constexpr const char* kClass = \"" << c.class_name << "\";\n"
    << "  static constexpr const auto& kJointNames = " << c.robot_namespace << "::kJointNames;\n"
    << "  static constexpr const auto& kLowerLimits = " << c.robot_namespace << "::kLowerLimits;\n"
    << "  static constexpr const auto& kUpperLimits = " << c.robot_namespace << "::kUpperLimits;\n"
    << "  static constexpr std::array<const char*, " << graph.params.size() << "> kParams = {";
  for (std::size_t i = 0; i < graph.params.size(); ++i)
    s << (i ? ", " : "") << '"' << symbolic::identifier(graph.params[i].name) << '"';
  s << "};\n  static void write(Params& p, const double* v) {\n";
  if (graph.params.empty()) s << "    (void)p;\n    (void)v;\n";
  for (std::size_t i = 0; i < graph.params.size(); ++i)
    s << "    p." << symbolic::identifier(graph.params[i].name) << " = v[" << i << "];\n";
  s << "  }\n  static void read(const Params& p, double* v) {\n";
  if (graph.params.empty()) s << "    (void)p;\n    (void)v;\n";
  for (std::size_t i = 0; i < graph.params.size(); ++i)
    s << "    v[" << i << "] = p." << symbolic::identifier(graph.params[i].name) << ";\n";
  s << "  }\n};\n\n}  // namespace" << (ns.empty() ? "" : " " + ns) << "\n\n";
  if (entry == nullptr) {
    s << "BONDC_EXPORT_CONTROLLER(" << c.qualified_name << ", Descriptor)\n";
    return s.str();
  }
  s << "BONDC_REGISTER_CONTROLLER(" << entry->variable << ", " << c.qualified_name << ", " << ns
    << "::Descriptor,\n                          \"" << graph.model << "\", \"" << entry->source_label << "\", \""
    << entry->top << "\",\n                          \"" << entry->code_hash << "\");\n";
  return s.str();
}

}  // namespace bondc::codegen
