#pragma once
/// @file
/// What `bondc run` leaves behind and decides: the criteria of the
/// scenario evaluated on the logged run, and the output folder (run.csv,
/// summary.md, manifest.csv and the plots of scripts/plot_experiment.py).

#include <string>
#include <vector>

#include "bondc/closedloop/scenario.h"
#include "bondc/experiments/table.h"
#include "support/diagnostics.h"

namespace bondc::closedloop {

/// Reports criteria on columns the run will not log, at the column's place
/// in the scenario file (with the closest column name). False on any.
bool check_criterion_columns(const Scenario& scenario, const std::vector<std::string>& columns,
                             DiagnosticEngine& diags);

struct CriterionResult {
  std::string text;   ///< e.g. "max(tm_e_flange) after 0.5 s <= 0.01"
  double value = 0.0; ///< the statistic
  bool pass = false;
};

/// Each criterion on `table` (a run with no sample after `after` fails).
std::vector<CriterionResult> evaluate_criteria(const Scenario& scenario, const experiments::Table& table);

/// What the summary says about the run besides the table.
struct RunFacts {
  std::string controller;  ///< model name
  std::string robot;
  int dof = 0;
  std::string passivity;   ///< the compiler's verdict
  std::string plant_error; ///< non-empty when the run stopped early
  double wall_seconds = 0.0;
  double simulated_seconds = 0.0;
};

/// Writes run.csv, summary.md and manifest.csv into scenario.out_dir and
/// draws the plots when asked. Returns an error naming the file; a plot
/// that cannot be drawn sets `warning`.
std::string write_run(const Scenario& scenario, const RunFacts& facts, const experiments::Table& table,
                      const std::vector<CriterionResult>& results, std::string& warning);

}  // namespace bondc::closedloop
