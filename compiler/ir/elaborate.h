#pragma once
/// @file
/// Elaboration: from the parsed files to one flat bond graph. Resolves names
/// (parameters, inputs, elements, states, submodel instances and ports),
/// checks element fields and port counts, inlines submodel instances (so a
/// submodel used twice yields two sets of elements), joins the bonds on both
/// sides of every submodel port, and infers multibond dimensions.

#include <optional>
#include <string>

#include "ir/graph.h"
#include "parse/module_loader.h"
#include "support/diagnostics.h"

namespace bondc {

struct ElaborateOptions {
  /// The model to analyse; empty means the last model of the root file.
  std::string top;
  /// Deepest submodel nesting accepted (guards against runaway recursion).
  int max_instance_depth = 64;
};

/// Elaborates `program`. Returns nullopt when no graph could be built (no
/// model, unknown top model); otherwise a graph, possibly with errors
/// reported to `diags` (callers stop when diags.has_errors()).
std::optional<ir::Graph> elaborate(const LoadedProgram& program, DiagnosticEngine& diags,
                                   const ElaborateOptions& options = {});

}  // namespace bondc
