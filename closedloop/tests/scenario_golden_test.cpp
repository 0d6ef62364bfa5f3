// Golden diagnostics of bad scenario files (tests/scenarios/NAME.toml and
// NAME.err, support/golden_cli.h): every check here happens before any C++
// is compiled.

#include "golden_cli.h"

namespace {

class BadScenario : public bondc::testing::GoldenCli {};

TEST_P(BadScenario, PrintsItsGoldenDiagnosticsAndExitsWithOne) {
  check(BONDC_SOURCE_DIR, BONDC_RUN_EXE, "tests/scenarios");
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BadScenario,
                         ::testing::ValuesIn(bondc::testing::golden_cases(BONDC_SOURCE_DIR, "tests/scenarios")),
                         bondc::testing::golden_case_name);

}  // namespace
