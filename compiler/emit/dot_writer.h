#pragma once
/// @file
/// Bond-graph diagrams in Graphviz DOT: element symbols ("Se:src", "0"),
/// bonds as half-arrows in the direction of positive power, the causal
/// stroke at the end that receives the effort, multibonds as double lines,
/// storage in derivative causality (red) and algebraic loops (orange)
/// highlighted, submodel instances as clusters.

#include <optional>
#include <ostream>
#include <string>

#include "analysis/causality.h"
#include "ir/graph.h"

namespace bondc {

/// Writes the graph; `causality` may be null (then no strokes are drawn).
void write_dot(std::ostream& out, const ir::Graph& graph, const Causality* causality);

/// Renders DOT text to `output` with Graphviz's `dot`, the format taken from
/// the file extension (svg, png, pdf). Returns an error message on failure.
std::optional<std::string> render_with_graphviz(const std::string& dot_text, const std::string& output);

}  // namespace bondc
