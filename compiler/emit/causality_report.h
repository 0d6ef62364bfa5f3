#pragma once
/// @file
/// The result of causality assignment, as a table for people and as JSON
/// for tools (`bondc causality [--json]`).
///
/// JSON schema (version 1):
///   { "model": str, "bonds": [ { "id", "name", "tail", "head", "dim",
///       "effort_set_by": "tail"|"head", "effort_setter": element,
///       "stroke_at": element, "assigned_in": "source"|"storage"|"arbitrary",
///       "effort_unit", "flow_unit" } ],
///     "storage": [ { "element", "kind", "causality": "integral"|"derivative" } ],
///     "algebraic_loops": [ { "resistor", "bonds": [names] } ],
///     "summary": { "integral", "derivative", "algebraic_loops", "conflicts" } }

#include <ostream>

#include "analysis/causality.h"
#include "ir/graph.h"

namespace bondc {

void write_causality_json(std::ostream& out, const ir::Graph& graph, const Causality& causality);
void write_causality_text(std::ostream& out, const ir::Graph& graph, const Causality& causality);

}  // namespace bondc
