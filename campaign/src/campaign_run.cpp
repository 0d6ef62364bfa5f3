#include "bondc/campaign/campaign_run.h"

#include <chrono>
#include <exception>
#include <sstream>

#include "bondc/campaign/run_metrics.h"
#include "bondc/closedloop/report.h"
#include "bondc/closedloop/toml_reader.h"

namespace bondc::campaign {

namespace {

// The first line of a diagnostic dump: the reason a row records.
std::string first_line(const std::string& text) {
  const std::string line = text.substr(0, text.find('\n'));
  return line.empty() ? "the scenario could not be prepared" : line;
}

// A parameter's value in a prepared run; nan when the model has none.
double param(const closedloop::PreparedRun& run, const std::string& name) {
  const bondc_controller_abi& abi = *run.controller.abi;
  for (int i = 0; i < abi.n_params; ++i)
    if (name == abi.param_names[i]) return run.model.params[std::size_t(i)];
  return std::nan("");
}

}  // namespace

bool check_dimensions(const Campaign& c, SourceManager& sources, DiagnosticEngine& diags) {
  // Run v * stride is dimension i at value v and every other list or grid
  // dimension at its first (the last dimension varies fastest): those runs
  // hold every list value and both ends of every grid. The uniform
  // dimensions are checked at run 0's draw (a unit or shape error shows
  // there; a value the scenario rejects within the range fails its run).
  std::size_t stride = std::size_t(c.samples);
  std::vector<std::size_t> runs{0};
  for (std::size_t i = c.dimensions.size(); i-- > 0;) {
    const Dimension& d = c.dimensions[i];
    if (d.kind == Dimension::Kind::kUniform) continue;
    for (std::size_t v = 1; v < d.size(); ++v)
      if (d.kind == Dimension::Kind::kList || v == d.size() - 1) runs.push_back(v * stride);
    stride *= d.size();
  }
  bool ok = true;
  for (std::size_t run : runs) {
    const std::optional<closedloop::Scenario> s =
        closedloop::load_scenario(c.scenario.string(), sources, diags, run_point(c, run).patches);
    ok = s.has_value() && ok;
    if (diags.has_errors()) break;
    if (s->runs.size() > 1) {
      // A run of a campaign is one controller on one scenario point.
      std::string names;
      for (const closedloop::Scenario& r : s->runs) names += (names.empty() ? "\"" : ", \"") + r.name + "\"";
      closedloop::TomlReader reader(c.file_id, sources, diags, "campaign");
      reader.error(reader.code("needs-run"), reader.range(*c.document->get("scenario")),
                   "the scenario has " + std::to_string(s->runs.size()) + " runs ([[run]]); a campaign runs one at a time",
                   "add a dimension that chooses them: key = \"run\", values = [" + names + "]");
      return false;
    }
  }
  return ok;
}

std::optional<closedloop::PreparedRun> prepare_point(const Campaign& c, const RunPoint& point, SourceManager& sources,
                                                     closedloop::ControllerMemo& controllers, bool no_cache,
                                                     std::ostream& err) {
  closedloop::ScenarioVariation variation{&sources, point.patches, &controllers};
  closedloop::RunOverrides overrides;
  overrides.no_cache = no_cache;
  return closedloop::prepare_run(c.scenario.string(), overrides, err, &variation);
}

RunRow run_point_row(const Campaign& c, const RunPoint& point, SourceManager& sources,
                     closedloop::ControllerMemo& controllers, int rank) {
  RunRow row;
  row.index = point.index;
  row.columns = point.columns;
  row.rank = rank;
  row.metrics.assign(kMetricCount, std::nan(""));
  for (const Limit& l : c.limits)
    if (!l.scale_by.empty()) row.params.push_back(std::nan(""));
  const auto start = std::chrono::steady_clock::now();
  try {
    std::ostringstream err;
    std::optional<closedloop::PreparedRun> run = prepare_point(c, point, sources, controllers, false, err);
    if (!run) {
      row.status = "failed";
      row.reason = first_line(err.str());
    } else {
      const closedloop::LoopResult result = closedloop::execute(*run);
      int failed = 0;
      for (const closedloop::CriterionResult& r : closedloop::evaluate_criteria(run->scenario, result.table))
        failed += !r.pass;
      row.metrics = run_metrics(result.table, failed);
      row.status = result.error.empty() ? "ok" : "failed";
      row.reason = result.error;
      std::size_t k = 0;
      for (const Limit& l : c.limits)
        if (!l.scale_by.empty()) row.params[k++] = param(*run, l.scale_by);
    }
  } catch (const std::exception& e) {
    row.status = "failed";
    row.reason = std::string("exception: ") + e.what();
  }
  row.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace bondc::campaign
