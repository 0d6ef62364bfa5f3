#pragma once
/// @file
/// Unit and shape checking of the bond graph.
///
/// Every bond carries an effort unit E and a flow unit F with E*F = W. The
/// elements constrain them: a C element with state q fixes E = J/[q]; an I
/// element with state p fixes E = [p]/s; sources fix E or F by their law's
/// unit; junctions equate the units of their bonds; a TF with modulus r
/// relates E1 = [r] E2 and a GY relates E1 E2 = [r] W. A resistor law
/// e = phi(f) must map the bond's flow unit to its effort unit; where nothing
/// else fixes the bond's units, the law itself does (e = r f with r in Ohm
/// gives E^2 = Ohm W, so E = V). Energies must be in joules and scalar;
/// laws must have the shape of their multibond.
///
/// The constraints are solved by a weighted union-find over the bonds' effort
/// units (E_x = c E_y^(+-1)), so the pass is near-linear in the graph size.

#include "ir/graph.h"
#include "support/diagnostics.h"

namespace bondc {

/// Checks expressions and infers `effort_unit`/`flow_unit` of every bond that
/// some element determines. Errors go to `diags`.
void check_units(ir::Graph& graph, DiagnosticEngine& diags);

}  // namespace bondc
