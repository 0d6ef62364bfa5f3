#pragma once
/// @file
/// One run of a campaign, and the checks before the first: the scenario
/// prepared with the run's patches (the controllers a process loaded are
/// kept: the runs of one model compile and load it once), executed, and
/// reduced to its row. A run never stops the campaign: whatever fails
/// (the scenario at this point, the plant's integration, an exception) is
/// the row's reason.

#include <iosfwd>

#include "bondc/campaign/campaign.h"
#include "bondc/campaign/results.h"
#include "bondc/campaign/run_plan.h"
#include "bondc/closedloop/run_setup.h"

namespace bondc::campaign {

/// Loads the scenario at every value of every dimension alone (grids and
/// ranges at their ends) and reports what it rejects, at the value in the
/// campaign file; false on any error. Compiles nothing.
bool check_dimensions(const Campaign& c, SourceManager& sources, DiagnosticEngine& diags);

/// Prepares run `point` (the controller from `controllers` or compiled;
/// diagnostics to `err`), or nullopt.
std::optional<closedloop::PreparedRun> prepare_point(const Campaign& c, const RunPoint& point, SourceManager& sources,
                                                     closedloop::ControllerMemo& controllers, bool no_cache,
                                                     std::ostream& err);

/// Runs `point` and returns its row.
RunRow run_point_row(const Campaign& c, const RunPoint& point, SourceManager& sources,
                     closedloop::ControllerMemo& controllers, int rank);

}  // namespace bondc::campaign
