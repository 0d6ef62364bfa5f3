#pragma once
/// @file
/// Counterexamples: a point of the declared parameter ranges at which an
/// expression that the prover could not show non-negative is negative. A
/// witness turns "not shown" into "false" (a negative resistance, an
/// indefinite stiffness) and names the parameters responsible.
///
/// The points tried are the parameters' values, then each parameter alone
/// at either finite end of its range, then every corner of the box of the
/// parameters involved (up to kMaxWitnessParams of them). Each expression
/// is evaluated exactly, with every double converted to the rational it
/// denotes; only an exact negative rational counts, so a witness is never
/// an artefact of rounding. Expressions that depend on anything but
/// parameters (states, inputs, port variables) are not searched.

#include <optional>
#include <vector>

#include <ginac/ginac.h>

#include "ir/graph.h"
#include "symbolic/symbols.h"

namespace bondc::passivity {

inline constexpr int kMaxWitnessParams = 10;

struct Witness {
  /// The parameters moved away from their values, with the value taken
  /// (an end of the declared range, SI). Empty: negative at the values.
  std::vector<std::pair<int, double>> moved;
  GiNaC::ex expression;  ///< the expression found negative
  GiNaC::ex value;       ///< its exact value there
};

std::optional<Witness> find_negative(const std::vector<GiNaC::ex>& expressions, const ir::Graph& graph,
                                     const symbolic::Symbols& symbols);

/// A value at which a resistor's power e*f, with the parameters at their
/// values, is exactly negative: every component of the port variable `port`
/// set to v, for v in +-1e-3, +-0.1, +-1, +-10, +-1e3 (SI). Only for an
/// expression of parameters and `port` alone.
struct PortWitness {
  GiNaC::numeric at;  ///< the value of the port variable
  GiNaC::ex value;    ///< the expression's exact value there
};
std::optional<PortWitness> find_negative_port_value(const GiNaC::ex& e, const std::vector<GiNaC::realsymbol>& port,
                                                    const ir::Graph& graph, const symbolic::Symbols& symbols);

/// The exact rational a double denotes.
GiNaC::numeric exact_rational(double v);

}  // namespace bondc::passivity
