// The rows files: what a rank appends reads back whole, a line cut off by
// a kill is ignored (and the next row starts on a fresh line), the first
// of two rows of one run wins.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace bondc::campaign
