#pragma once
/// @file
/// Modulated storage: a C or I element whose energy H depends on something
/// other than its own state and the parameters (an input, the time t, the
/// state of another element). Its energy then changes by
///
///   P_mod = sum over signals s of  dH/ds * s'
///
/// without any power flowing through its port, which is what breaks
/// passivity under time-varying stiffness (dissertation, sec. 3.4.6). An
/// energy tank guard pays P_mod from the tank (docs/design.md, "Energy
/// tanks"); code generation uses storage_modulations() for the dH/ds of a
/// guarded storage, with s' = 1 for t, the state's right-hand side for a
/// state, and the input's time derivative for an input.

#include <optional>
#include <vector>

#include <ginac/ginac.h>

#include "ir/graph.h"
#include "symbolic/symbols.h"

namespace bondc::passivity {

struct Modulation {
  enum class Signal { kInput, kTime, kState };
  Signal kind = Signal::kTime;
  /// The input (index into Graph::inputs) or the state component (index in
  /// Symbols' state order); -1 for the time.
  int index = -1;
  GiNaC::realsymbol symbol;  ///< the signal's symbol in H
  GiNaC::ex dH;              ///< dH/ds, in J per unit of the signal
};

/// The energy H of storage element `element` as GiNaC expression (a
/// scalar), or nullopt when its law does not lower (the equation stage
/// reports that).
std::optional<GiNaC::ex> storage_energy(const ir::Graph& graph, const symbolic::Symbols& symbols, int element);

/// What modulates the energy of storage element `element`, in the order
/// inputs, t, other states; empty when H depends on its own state and
/// parameters only.
std::vector<Modulation> storage_modulations(const ir::Graph& graph, const symbolic::Symbols& symbols, int element);

}  // namespace bondc::passivity
