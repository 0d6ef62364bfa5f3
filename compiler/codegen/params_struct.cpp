#include "codegen/params_struct.h"

#include <cmath>
#include <sstream>

#include "codegen/cpp_expr_writer.h"
#include "symbolic/symbols.h"

namespace bondc::codegen {
namespace {

std::string range_comment(const ir::Param& p) {
  if (std::isinf(p.lower) && std::isinf(p.upper)) return "";
  auto bound = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : double_literal(v); };
  return ", in [" + bound(p.lower) + ", " + bound(p.upper) + "]";
}

}  // namespace

std::string params_struct(const ir::Graph& graph) {
  std::ostringstream h;
  h << "  /// Parameters with the model's defaults (SI).\n  struct Params {\n";
  for (const ir::Param& p : graph.params)
    h << "    double " << symbolic::identifier(p.name) << " = " << double_literal(p.value) << ";  ///< "
      << p.unit.str() << range_comment(p) << "\n";
  h << "  };\n\n";
  return h.str();
}

}  // namespace bondc::codegen
