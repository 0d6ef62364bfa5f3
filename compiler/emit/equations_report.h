#pragma once
/// @file
/// A model's equations (`bondc equations [--json]`): the state with units
/// and initial values, H, the external ports, the port-Hamiltonian matrices
/// J, R, G (and P, M, S when a port has feed-through), the explicit
/// right-hand sides or the DAE with the reason for each residual, the
/// outputs, the supplied and dissipated powers.
///
/// JSON schema (version 1):
///   { "model", "form": "ode"|"dae",
///     "states": [ { "name", "element", "unit", "initial", "independent", "dH" } ],
///     "H", "ports": [ { "element", "imposes": "effort"|"flow", "u": [..],
///       "value": [..], "y": [..], "power" } ],
///     "ph": null | { "J": [[..]], "R", "G", "P", "M", "S" }, "ph_missing",
///     "xdot": [..], "algebraic": [..], "residuals": [ { "expr", "reason" } ],
///     "resistors": [ { "element", "torn", "e": [..], "f": [..] } ],
///     "dissipated_power",
///     "tanks": [ { "name", "tau", "x", "x0", "T_min", "T_max", "P_mod", "guards": [..] } ] }
/// Expressions are strings in GiNaC's syntax (`^` for powers).

#include <ostream>

#include "equations/equations.h"
#include "ir/graph.h"

namespace bondc {

void write_equations_text(std::ostream& out, const ir::Graph& graph, const equations::Equations& eq);
void write_equations_json(std::ostream& out, const ir::Graph& graph, const equations::Equations& eq);

}  // namespace bondc
