// Golden diagnostics of bad campaign files (tests/campaigns/bad/NAME.toml
// and NAME.err, support/golden_cli.h): the campaign's own keys, and the
// scenario's checks of each swept value, reported in the campaign file.
// Nothing is compiled or run.

#include "golden_cli.h"

namespace {

class BadCampaign : public bondc::testing::GoldenCli {};

TEST_P(BadCampaign, PrintsItsGoldenDiagnosticsAndExitsWithOne) {
  check(BONDC_SOURCE_DIR, BONDC_CAMPAIGN_EXE, "tests/campaigns/bad");
}

INSTANTIATE_TEST_SUITE_P(Campaigns, BadCampaign,
                         ::testing::ValuesIn(bondc::testing::golden_cases(BONDC_SOURCE_DIR, "tests/campaigns/bad")),
                         bondc::testing::golden_case_name);

}  // namespace
