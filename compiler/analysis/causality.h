#pragma once
/// @file
/// Causality assignment by the Sequential Causality Assignment Procedure
/// (Karnopp, Margolis and Rosenberg):
///
///   1. sources (and top-level ports with declared causality) take their
///      fixed causality, each propagated through junctions and two-ports;
///   2. storage elements take integral causality where still free, in
///      declaration order, each propagated; storage forced the other way is
///      in derivative causality (a dependent state);
///   3. resistors (then free ports, then any bond left) take an arbitrary
///      causality, each propagated; a resistor chosen here closes an
///      algebraic loop.
///
/// Causal conflicts (two effort sources on one 0-junction, a flow source
/// forced to set an effort, ...) are errors naming the bonds involved.
/// Every bond is assigned once and every element's rule is settled once, so
/// the procedure is linear in the size of the graph.
///
/// Convention: the causal stroke sits at the end of a bond that *receives*
/// the effort (the other end sets it).

#include <vector>

#include "ir/graph.h"
#include "support/diagnostics.h"

namespace bondc {

struct Causality {
  enum class End { kUnassigned, kTail, kHead };
  enum class Phase { kSource, kStorage, kArbitrary };

  /// Per bond: which end sets the effort (the stroke is at the other end).
  std::vector<End> effort_setter;
  /// Per bond: the element whose choice led to this bond's causality.
  std::vector<int> origin;
  /// Per bond: the phase in which it was assigned.
  std::vector<Phase> phase;

  std::vector<int> integral;    ///< storage elements in integral causality
  std::vector<int> derivative;  ///< storage elements in derivative causality

  struct AlgebraicLoop {
    int resistor = -1;        ///< the resistor whose causality was chosen freely
    std::vector<int> bonds;   ///< bonds whose causality that choice fixed
  };
  std::vector<AlgebraicLoop> algebraic_loops;
  int conflicts = 0;

  /// True when `element` sets the effort on `bond`.
  bool sets_effort(const ir::Graph& g, int bond, int element) const {
    End e = effort_setter[static_cast<std::size_t>(bond)];
    const ir::Bond& b = g.bonds[static_cast<std::size_t>(bond)];
    return (e == End::kTail && b.tail == element) || (e == End::kHead && b.head == element);
  }
  /// The element at the stroke end (the one receiving the effort); -1 if unassigned.
  int stroke_element(const ir::Graph& g, int bond) const {
    End e = effort_setter[static_cast<std::size_t>(bond)];
    if (e == End::kUnassigned) return -1;
    const ir::Bond& b = g.bonds[static_cast<std::size_t>(bond)];
    return e == End::kTail ? b.head : b.tail;
  }
};

/// Runs SCAP on `graph`. Conflicts are errors, derivative causality and
/// algebraic loops are warnings, all reported to `diags`.
Causality assign_causality(const ir::Graph& graph, DiagnosticEngine& diags);

}  // namespace bondc
