#pragma once
/// @file
/// Unit and shape checking of the bond graph.
///
/// Every bond carries an effort unit E and a flow unit F with E*F = W, per
/// component: a multibond may mix units (a twist is m/s, m/s, m/s, rad/s,
/// rad/s, rad/s; a wrench N, N, N, N*m, N*m, N*m). The elements constrain
/// them: a C element with state q fixes E = J/[q]; an I element with state p
/// fixes E = [p]/s; sources fix E or F by their law's unit; storage fixes
/// all components of its multibond alike, a source per component (a list
/// law may mix units: a wrench [fx, fy, fz, mx, my, mz]); junctions equate
/// the units of their bonds component by component; a TF with modulus r
/// relates E1 = [r] E2 and a GY relates E1 E2 = [r] W, component by
/// component for a scalar r; a matrix r has one unit for all entries and
/// makes every component of p1 depend on every component of p2, so each
/// port then carries one unit (the two ports may differ in dimension). A
/// resistor law e = phi(f) must map the bond's flow unit to its effort unit;
/// a law whose components have different units (typed with the port unit
/// unknown: [bt*f[0], ..., br*f[5]]) does so per component, f[k] having
/// component k's unit, any other gives all components of its multibond one
/// unit; where nothing else
/// fixes the bond's units, the law itself does (e = r f with r in Ohm gives
/// E^2 = Ohm W, so E = V). Energies must be in joules and scalar; laws must
/// have the shape of their multibond. Expressions are typed per component
/// for vectors only (uniform vectors keep one unit): + and - compare
/// component-wise, a scalar scales each component, dot() needs one unit for
/// all products, norm/sum of a mixed vector are errors; a matrix has one unit.
///
/// An element that fixes its port units itself (`Element::port_effort_units`
/// non-empty for a port: robot joints and frames, kernel-backed elements)
/// pins each component of that port's bond to the given unit (their count
/// must be the bond's dimension, else a dimension-mismatch error), and its
/// law is not typed: a one-port's law when its port is pinned, a two-port's
/// modulus when either port is (the modulus concerns both; a robot frame's
/// J_b(q) is no language expression, so the frame pins both ports, which
/// may then differ in dimension). Pins are applied after junctions and
/// two-ports and before storage, sources and resistors, so a conflict with
/// them is reported at the law.
///
/// Diagnostics about a multibond whose components do not (yet) share one
/// unit, or about a constraint that is not uniform, name the component,
/// counted from 0 as the language indexes vectors ("component 3 of bond
/// 'b'"); a uniform multibond keeps the messages of a scalar bond.
///
/// The constraints are solved by a weighted union-find over the effort units
/// of the bonds' components (E_x = c E_y^(+-1); one variable per component,
/// bond b's at an offset, dimensions being inferred in elaboration), with a
/// number of relations linear in the components, so the pass is near-linear
/// in the graph size.

#include "ir/graph.h"
#include "support/diagnostics.h"

namespace bondc {

/// Checks expressions and infers the units of every bond that some element
/// determines: `Bond::effort_units` (one per component) when all components
/// are known, and `effort_unit`/`flow_unit` only when moreover they are all
/// equal (so they stay unset on a mixed bond). Errors go to `diags`.
void check_units(ir::Graph& graph, DiagnosticEngine& diags);

}  // namespace bondc
