#pragma once
/// @file
/// Reads a scenario file (TOML, docs/scenarios.md) into a Scenario. Every
/// problem is a diagnostic at its file:line:col in the form of
/// support/diagnostics.h: TOML syntax, unknown keys (with the closest known
/// one), wrong types, wrong units, non-finite numbers, missing files.

#include <optional>
#include <string>

#include "bondc/closedloop/scenario.h"
#include "support/diagnostics.h"

namespace bondc::closedloop {

/// Loads `path` into `diags.sources()` (which must be `sources`) and reads
/// it. Returns nullopt when any error was reported.
std::optional<Scenario> load_scenario(const std::string& path, SourceManager& sources, DiagnosticEngine& diags);

}  // namespace bondc::closedloop
