#pragma once
/// @file
/// The result of causality assignment, as a table for people and as JSON
/// for tools (`bondc causality [--json]`).
///
/// JSON schema (version 1):
///   { "model": str, "bonds": [ { "id", "name", "tail", "head", "dim",
///       "effort_set_by": "tail"|"head", "effort_setter": element,
///       "stroke_at": element, "assigned_in": "source"|"storage"|"arbitrary",
///       "effort_unit", "flow_unit", "effort_units", "flow_units" } ],
///     "storage": [ { "element", "kind", "causality": "integral"|"derivative" } ],
///     "algebraic_loops": [ { "resistor", "bonds": [names] } ],
///     "summary": { "integral", "derivative", "algebraic_loops", "conflicts" } }
///
/// Units: "effort_units" and "flow_units" list one unit per component
/// (["N", "N", "N", "J", "J", "J"] for a wrench: units print by dimension,
/// so a torque N*m prints as J), or are empty when some
/// component's unit is unknown. "effort_unit" and "flow_unit" are the one
/// unit all components share, "mixed" when the components' units differ
/// (read the lists then), "?" when unknown. The text table prints
/// "(N, m/s)", or for a mixed bond the lists: "([N, J], [m/s, 1/s])".

#include <ostream>

#include "analysis/causality.h"
#include "ir/graph.h"

namespace bondc {

void write_causality_json(std::ostream& out, const ir::Graph& graph, const Causality& causality);
void write_causality_text(std::ostream& out, const ir::Graph& graph, const Causality& causality);

}  // namespace bondc
