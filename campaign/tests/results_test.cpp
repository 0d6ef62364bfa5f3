// The rows files: what a rank appends reads back whole, a line cut off by
// a kill is ignored (and the next row starts on a fresh line), the first
// of two rows of one run wins. A limit of one [[run]] bounds that run's
// rows alone.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "bondc/campaign/campaign.h"
#include "bondc/campaign/results.h"
#include "bondc/campaign/run_metrics.h"
#include "bondc/campaign/run_plan.h"

namespace bondc::campaign {
namespace {

namespace fs = std::filesystem;

RunRow row(const Campaign& c, std::size_t index, double force) {
  RunRow r;
  r.index = index;
  r.status = "ok";
  r.columns = run_point(c, index).columns;
  r.metrics.assign(kMetricCount, std::nan(""));
  r.metrics[*find_metric("max_contact_force")] = force;
  r.params = {0.3};
  r.wall_seconds = 0.5;
  r.reason = "a \"quoted\", reason";
  return r;
}

TEST(CampaignRows, ReadBackWholeAndSurviveACutOffLine) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const std::optional<Campaign> c = load_campaign("tests/campaigns/small.toml", sources, diags);
  ASSERT_TRUE(c);
  const fs::path dir = fs::temp_directory_path() / ("bondc_rows_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    RowWriter w(*c, dir, 0);
    ASSERT_TRUE(w.append(row(*c, 3, 12.5)));
  }
  // A kill in the middle of a line.
  std::ofstream(dir / "rows" / "rank-0.csv", std::ios::app) << "4,ok,0.3,0,0.3";
  {
    RowWriter w(*c, dir, 0);
    ASSERT_TRUE(w.append(row(*c, 5, 1.0 / 3.0)));
    RowWriter other(*c, dir, 1);
    ASSERT_TRUE(other.append(row(*c, 3, 99.0)));  // a duplicate of run 3
  }
  const std::map<std::size_t, RunRow> rows = read_rows(*c, dir);
  ASSERT_EQ(rows.size(), 2u) << std::ifstream(dir / "rows" / "rank-0.csv").rdbuf();
  EXPECT_EQ(rows.at(3).metrics[*find_metric("max_contact_force")], 12.5);
  EXPECT_EQ(rows.at(5).metrics[*find_metric("max_contact_force")], 1.0 / 3.0);  // round trip
  EXPECT_EQ(rows.at(5).columns, run_point(*c, 5).columns);
  EXPECT_EQ(rows.at(5).reason, "a \"quoted\", reason");
  EXPECT_TRUE(std::isnan(rows.at(5).metrics[*find_metric("max_l_c")]));
  fs::remove_all(dir);
}

// The bundled ch4 campaign: 2 runs x 2 regions x 100 contact points; its
// L_c limit is the budget's and scales by each row's L_max, which the
// classical controller does not have.
TEST(CampaignRows, ALimitOfOneRunBoundsThatRunAlone) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const std::optional<Campaign> c = load_campaign("models/campaigns/ch4_safety.toml", sources, diags);
  ASSERT_TRUE(c);
  ASSERT_EQ(c->run_count(), 400u);
  ASSERT_NE(c->run_dimension(), nullptr);
  ASSERT_EQ(c->limits.size(), 1u);
  const std::size_t l_c = *find_metric("max_l_c");
  // The contact points vary fastest: runs 0-199 are the classical stop's.
  auto rows_with = [&](double budget_l_c, double budget_l_max) {
    std::map<std::size_t, RunRow> rows;
    for (std::size_t i = 0; i < c->run_count(); ++i) {
      RunRow r = row(*c, i, 100.0);
      const bool budget = i >= 200;
      EXPECT_EQ(r.columns[1], budget ? "\"energy_budget\"" : "\"classical_stop\"") << i;
      r.metrics[l_c] = budget ? budget_l_c : 1.29;
      r.params = {budget ? budget_l_max : std::nan("")};
      rows.emplace(i, std::move(r));
    }
    return rows;
  };
  const fs::path dir = fs::temp_directory_path() / ("bondc_limit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::string report, error;
  EXPECT_EQ(write_results(*c, dir, rows_with(0.52, 0.52), 1, "rerun", report, error), 0) << report << error;
  EXPECT_NE(report.find("pass max_l_c of run energy_budget <= 1.01 * L_max"), std::string::npos) << report;
  report.clear();
  EXPECT_EQ(write_results(*c, dir, rows_with(0.6, 0.52), 1, "rerun", report, error), 1) << report;
  EXPECT_NE(report.find("FAIL max_l_c of run energy_budget"), std::string::npos) << report;
  report.clear();
  // A budget run whose controller has no L_max cannot be shown to hold.
  EXPECT_EQ(write_results(*c, dir, rows_with(0.1, std::nan("")), 1, "rerun", report, error), 1) << report;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace bondc::campaign
