#pragma once
/// @file
/// Reads a scenario file (TOML, docs/scenarios.md) into a Scenario. Every
/// problem is a diagnostic at its file:line:col in the form of
/// support/diagnostics.h: TOML syntax, unknown keys (with the closest known
/// one), wrong types, wrong units, non-finite numbers, missing files.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "bondc/closedloop/scenario.h"
#include "support/diagnostics.h"

namespace bondc::closedloop {

/// A value put in place of the scenario file's, e.g. one point of a
/// campaign (campaign/): `key` is a dotted path whose parts may index the
/// file's arrays of tables from 0 ("plane[0].origin", "control.duration",
/// "controller.params.k_p"; missing tables are created). The loader reads
/// `value` as if the file held it, reports its problems at `where`, a node
/// of a TOML document parsed from `origin` (loaded into the same
/// SourceManager, with its path as the document's path), and resolves a
/// relative path in it from `origin`'s directory.
/// One key is not a value but a choice: `run` names one of the file's
/// [[run]] tables, and the scenario keeps that run alone (a campaign's
/// controller variants).
inline constexpr const char* kRunSelector = "run";

struct ScenarioPatch {
  std::string key;
  std::shared_ptr<const toml::node> value;
  const toml::node* where = nullptr;
  FileId origin = 0;
};

/// Loads `path` into `diags.sources()` (which must be `sources`; a file of
/// that path already there is read as it is), applies the patches in
/// order and reads it. Returns nullopt when any error was
/// reported.
std::optional<Scenario> load_scenario(const std::string& path, SourceManager& sources, DiagnosticEngine& diags,
                                      const std::vector<ScenarioPatch>& patches = {});

}  // namespace bondc::closedloop
