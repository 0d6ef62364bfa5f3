// The runs of a campaign by index: the grid in mixed radix, the draws a
// function of (seed, run) alone, every value patched where the file says.

#include <gtest/gtest.h>

#include <set>

#include "bondc/campaign/campaign.h"
#include "bondc/campaign/run_plan.h"

namespace bondc::campaign {
namespace {

Campaign small(SourceManager& sources, DiagnosticEngine& diags) {
  std::optional<Campaign> c = load_campaign("tests/campaigns/small.toml", sources, diags);
  EXPECT_TRUE(c.has_value()) << [&] {
    std::ostringstream s;
    diags.print(s);
    return s.str();
  }();
  return c ? std::move(*c) : Campaign{};
}

TEST(CampaignPlan, RunsAreTheGridTimesTheSamples) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  const Campaign c = small(sources, diags);
  EXPECT_EQ(c.run_count(), 12u);  // 1 duration x 2 walls x 2 budgets x 3 draws
  EXPECT_EQ(dimension_columns(c),
            (std::vector<std::string>{"control.duration", "wall_x", "wall_y", "wall_z", "controller.params.L_max",
                                      "plant.viscous_friction"}));
  // The last grid dimension varies fastest; the draws within a point.
  const RunPoint r0 = run_point(c, 0), r3 = run_point(c, 3), r6 = run_point(c, 6);
  EXPECT_EQ(r0.columns[2], "0.3");
  EXPECT_EQ(r0.columns[4], "0.25");
  EXPECT_EQ(r3.columns[4], "0.3");
  EXPECT_EQ(r3.columns[2], "0.3");
  EXPECT_EQ(r6.columns[2], "0.35");
  EXPECT_EQ(r6.columns[4], "0.25");
  ASSERT_EQ(r0.patches.size(), 4u);
  EXPECT_EQ(r0.patches[1].key, "plane[0].origin");
  EXPECT_EQ(r0.patches[2].value->as_string()->get(), "0.25 J");  // in the unit as written
}

TEST(CampaignPlan, DrawsDependOnTheSeedAndTheRunOnly) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  Campaign c = small(sources, diags);
  std::set<std::string> seen;
  for (std::size_t i = 0; i < c.run_count(); ++i) {
    const RunPoint p = run_point(c, i);
    const double v = std::stod(p.columns.back());
    EXPECT_GE(v, 0.05);
    EXPECT_LE(v, 0.2);
    seen.insert(p.columns.back());
    // Out of order, or again: the same run.
    EXPECT_EQ(run_point(c, i).columns, p.columns);
  }
  EXPECT_EQ(seen.size(), c.run_count());
  const std::string before = run_point(c, 3).columns.back();
  c.seed = 8;
  EXPECT_NE(run_point(c, 3).columns.back(), before);
}

}  // namespace
}  // namespace bondc::campaign
