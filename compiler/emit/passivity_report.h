#pragma once
/// @file
/// The passivity verdict of a model (`bondc passivity [--json]`).
///
/// Text: the findings in clang's format (`file:line:col: warning: ...
/// [passivity-<kind>]`, the source line with a caret, then the notes),
/// a header naming the model and its external ports, one line per check
/// (subject, result, how it was shown), and the verdict last:
///   verdict: passive | passive-with-guard (...) | not-proved (N obstacles)
///
/// JSON schema (version 1):
///   { "model", "verdict": "passive"|"passive-with-guard"|"not-proved",
///     "ports": [ { "element", "imposes": "effort"|"flow" } ],
///     "checks": [ { "check": "power-continuity"|"ph-form"|"source"|"storage"|
///                   "resistor", "element" (absent for the structure),
///                   "result": "proved"|"guarded"|"implied"|"not-proved"|"n/a",
///                   "detail" } ],
///     "guards": [ { "name", "x0", "T_min", "T_max" (SI; null for inf),
///                   "storages": [ { "element", "modulations":
///                                   [ { "signal", "dH" } ] } ] } ],
///     "findings": [ { "severity": "warning"|"note", "code", "message",
///                     "file", "line", "column" (absent without a location),
///                     "notes": [ { "message", "file", "line", "column" } ] } ] }
/// Expressions are strings in GiNaC's syntax.

#include <ostream>

#include "equations/equations.h"
#include "ir/graph.h"
#include "passivity/report.h"
#include "support/source_manager.h"

namespace bondc {

void write_passivity_text(std::ostream& out, const SourceManager& sources, const ir::Graph& graph,
                          const equations::Equations& eq, const passivity::Report& report);
void write_passivity_json(std::ostream& out, const SourceManager& sources, const ir::Graph& graph,
                          const equations::Equations& eq, const passivity::Report& report);

}  // namespace bondc
