#include "bondc/closedloop/report.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "support/plot_script.h"
#include "support/spelling.h"

namespace bondc::closedloop {

namespace {

std::string statistic_name(Criterion::Statistic s) {
  for (const auto& [name, statistic] : kStatistics)
    if (statistic == s) return std::string(name);
  return "?";
}

std::string fmt(double v) { return experiments::format_number(v); }

}  // namespace

bool check_criterion_columns(const Scenario& s, const std::vector<std::string>& columns, DiagnosticEngine& diags) {
  bool ok = true;
  for (const Criterion& c : s.criteria) {
    if (std::find(columns.begin(), columns.end(), c.column.value) != columns.end()) continue;
    auto b = diags.error("scenario-unknown-column", c.column.where, "the run logs no column '" + c.column.value + "'");
    if (auto near = closest_spelling(c.column.value, columns)) b.note("did you mean '" + *near + "'?");
    else b.note("the columns are listed in summary.md and docs/scenarios.md");
    ok = false;
  }
  return ok;
}

std::vector<CriterionResult> evaluate_criteria(const Scenario& s, const experiments::Table& table) {
  std::vector<CriterionResult> out;
  const std::vector<double> t = table.column("t");
  for (const Criterion& c : s.criteria) {
    const std::vector<double> v = table.column(c.column.value);
    std::vector<double> window;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (t[i] >= c.after) window.push_back(v[i]);
    CriterionResult r;
    r.text = statistic_name(c.statistic) + "(" + c.column.value + ")";
    if (c.after > 0.0) r.text += " after " + fmt(c.after) + " s";
    if (c.at_least) r.text += " >= " + fmt(*c.at_least);
    if (c.at_least && c.at_most) r.text += " and";
    if (c.at_most) r.text += " <= " + fmt(*c.at_most);
    if (window.empty()) {
      r.value = std::numeric_limits<double>::quiet_NaN();
      out.push_back(r);
      continue;
    }
    switch (c.statistic) {
      case Criterion::Statistic::kMax: r.value = *std::max_element(window.begin(), window.end()); break;
      case Criterion::Statistic::kMin: r.value = *std::min_element(window.begin(), window.end()); break;
      case Criterion::Statistic::kMaxAbs:
        r.value = 0.0;
        for (double x : window) r.value = std::max(r.value, std::abs(x));
        break;
      case Criterion::Statistic::kFinal: r.value = window.back(); break;
      case Criterion::Statistic::kRms: {
        double sum = 0.0;
        for (double x : window) sum += x * x;
        r.value = std::sqrt(sum / static_cast<double>(window.size()));
        break;
      }
    }
    // A NaN statistic fails every bound.
    r.pass = !std::isnan(r.value);
    if (c.at_least) r.pass = r.pass && r.value >= *c.at_least;
    if (c.at_most) r.pass = r.pass && r.value <= *c.at_most;
    out.push_back(r);
  }
  return out;
}

std::string write_run(const Scenario& s, const RunFacts& f, const experiments::Table& table,
                      const std::vector<CriterionResult>& results, std::string& warning) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(s.out_dir, ec);
  if (ec) return s.out_dir.string() + ": error: cannot create the folder (" + ec.message() + ")";
  if (std::string err = table.write_csv((s.out_dir / "run.csv").string()); !err.empty()) return err;
  std::ofstream manifest(s.out_dir / "manifest.csv", std::ios::binary);
  manifest << "experiment,name,label,file\n"
           << s.name << ',' << f.controller << ",\"" << f.controller << " on " << f.robot << "\",run.csv\n";
  manifest.close();

  std::ostringstream md;
  md << "# " << s.name << "\n\n";
  if (!s.description.empty()) md << s.description << "\n\n";
  md << "| | |\n|---|---|\n"
     << "| scenario | " << s.file.string() << " |\n"
     << "| controller | " << f.controller << " (" << s.controller.value.string() << "), passivity: " << f.passivity
     << " |\n"
     << "| robot | " << f.robot << ", " << f.dof << " joints |\n"
     << "| plant | " << (s.engine.value == PlantEngine::kCvode ? "the robot's bond graph on CVODE" : "Simbody")
     << ", URDF " << (s.urdf ? s.urdf->value.string() : std::string("of the model")) << " |\n"
     << "| period | " << fmt(s.period * 1e3) << " ms (zero-order hold) |\n"
     << "| simulated | " << fmt(f.simulated_seconds) << " s of " << fmt(s.duration) << " s |\n"
     << "| wall time | " << fmt(std::round(f.wall_seconds * 1e3) / 1e3) << " s (real-time factor "
     << fmt(std::round(f.simulated_seconds / std::max(f.wall_seconds, 1e-9) * 100) / 100) << ") |\n\n";
  if (!f.plant_error.empty()) md << "**The run stopped early:** " << f.plant_error << "\n\n";
  if (!table.rows.empty()) {
    md << "## End of the run\n\n| column | final | min | max |\n|---|---|---|---|\n";
    for (const char* name : {"plant_balance", "controller_balance", "controller_received", "kinetic",
                             "environment_energy", "contact_force", "tm_storage"}) {
      const std::vector<double> v = table.column(name);
      if (v.empty()) continue;
      md << "| " << name << " | " << fmt(v.back()) << " | " << fmt(*std::min_element(v.begin(), v.end())) << " | "
         << fmt(*std::max_element(v.begin(), v.end())) << " |\n";
    }
    md << "\n";
  }
  if (!results.empty()) {
    md << "## Criteria\n\n| criterion | value | |\n|---|---|---|\n";
    for (const CriterionResult& r : results)
      md << "| " << r.text << " | " << fmt(r.value) << " | " << (r.pass ? "pass" : "**FAIL**") << " |\n";
    md << "\n";
  }
  md << "Columns of run.csv: ";
  for (std::size_t i = 0; i < table.columns.size(); ++i) md << (i ? ", " : "") << table.columns[i];
  md << "\n";
  std::ofstream summary(s.out_dir / "summary.md", std::ios::binary);
  summary << md.str();
  summary.close();
  if (!manifest || !summary) return s.out_dir.string() + ": error: writing manifest.csv or summary.md failed";
  if (!s.plots) return {};
  const PlotOutcome plot = run_plot_script("plot_experiment.py", "BONDC_PLOT_EXPERIMENT_SCRIPT", s.out_dir.string());
  if (plot.kind == PlotOutcome::Kind::kFailed) return plot.message;
  if (plot.kind == PlotOutcome::Kind::kUnavailable) warning = plot.message;
  return {};
}

}  // namespace bondc::closedloop
