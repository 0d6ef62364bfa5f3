#pragma once
/// @file
/// The checks of passivity verification, one per file: the interconnection
/// (structure.cpp), the sources (source.cpp), every storage (storage.cpp),
/// every resistor (resistor.cpp). Each appends its Check line and its
/// findings to the report; verify.cpp runs them and decides the verdict.

#include <optional>
#include <string>

#include <ginac/ginac.h>

#include "equations/equations.h"
#include "ir/graph.h"
#include "passivity/bounds.h"
#include "passivity/report.h"
#include "passivity/witness.h"
#include "symbolic/symbols.h"

namespace bondc::passivity {

struct Context {
  const ir::Graph& graph;
  const symbolic::Symbols& symbols;
  const equations::Equations& equations;
  /// Parameters over their declared ranges (fixed at their values when no
  /// range is declared), t >= 0, everything else any real.
  Domain domain;
};

Context make_context(const ir::Graph& graph, const symbolic::Symbols& symbols, const equations::Equations& eq);

/// Psi + Psi^T = 0.
void check_power_continuity(const Context& cx, Report& out);
/// J = -J^T and [R P; P^T S] PSD, when the pH form exists. `rest_proved`:
/// power continuity and every resistor were proved, so that the matrix
/// test is implied by them and a counterexample means inconsistent
/// equations.
void check_ph_form(const Context& cx, bool rest_proved, Report& out);
/// A source whose law reads a state.
void check_source(const Context& cx, const equations::ExternalPort& port, Report& out);
/// Modulation (and its guard) and a lower bound of H.
void check_storage(const Context& cx, int element, Report& out);
/// e*f >= 0.
void check_resistor(const Context& cx, int element, Report& out);

/// A controller element (equations::ControllerTerms): a spring's or gravity
/// compensation's energy bounded below, a designed damper dissipative.
void check_controller_element(const Context& cx, const equations::ControllerTerms& c, Report& out);

// Helpers shared by the checks.

/// B with |U_g(q)| <= B for every q of a robot with revolute joints (or no
/// gravity); nullopt when a prismatic joint moves along gravity.
std::optional<double> gravity_energy_bound(const ir::Robot& robot);

/// The text of an expression, independent of GiNaC's run-dependent term
/// order (symbolic/canonical.h).
std::string text(const GiNaC::ex& e);
/// A number as the report prints it (6 significant digits).
std::string text(double v);
/// What the prover assumed about the symbols in `e`: "c in [-1, 5]",
/// "m = 2 (no range declared)", "u: any value (input)", "t >= 0".
std::string assumptions(const Context& cx, const GiNaC::ex& e);
/// Notes for a counterexample: one per moved parameter, at its
/// declaration, and the value found negative.
void add_witness_notes(const Context& cx, Diagnostic& d, const Witness& w, const std::string& what);

}  // namespace bondc::passivity
