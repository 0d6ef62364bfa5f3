#pragma once
/// @file
/// Static passivity verification of a model with respect to its external
/// ports (sources and top-level ports), from its equations.
///
/// The proof (docs/design.md, "Passivity verification"): if the junction
/// structure is power continuous (Psi + Psi^T = 0), every storage energy H_i
/// depends on its own state and the parameters only and is bounded below,
/// every resistor has e^T f >= 0, and no source reads a state, then
///   dH/dt = sum over ports of u^T y - sum over resistors of e^T f
///        <= sum over ports of u^T y,
/// so H - inf H is a storage function: the model is passive. A storage
/// modulated by a signal s adds dH/ds * s' to dH/dt; with an energy tank
/// guard that power is drawn from the tank, H + T is the storage function,
/// and the verdict is passive-with-guard. Every check the prover cannot
/// complete is a finding naming the element and the reason; the verdict is
/// then not-proved (which is not a proof of the contrary, unless a finding
/// gives a counterexample).

#include "equations/equations.h"
#include "ir/graph.h"
#include "passivity/report.h"
#include "symbolic/symbols.h"

namespace bondc::passivity {

Report verify_passivity(const ir::Graph& graph, const symbolic::Symbols& symbols, const equations::Equations& eq);

}  // namespace bondc::passivity
