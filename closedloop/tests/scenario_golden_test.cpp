// Golden diagnostics of bad scenario files: `bondc-run NAME.toml` run from
// the source tree on every tests/scenarios/NAME.toml must print NAME.err
// byte for byte on stderr, nothing on stdout, and exit with 1. Every check
// here happens before any C++ is compiled. BONDC_UPDATE_GOLDEN=1 rewrites
// the .err files (then review the diff).

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> cases() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(BONDC_SOURCE_DIR) / "tests/scenarios"))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class BadScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScenario, PrintsItsGoldenDiagnosticsAndExitsWithOne) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_scenario_golden_" + GetParam());
  fs::create_directories(dir);
  const fs::path out = dir / "stdout", err = dir / "stderr";
  const std::string toml = "tests/scenarios/" + GetParam() + ".toml";
  const std::string command = "cd '" BONDC_SOURCE_DIR "' && '" BONDC_RUN_EXE "' " + toml + " >'" + out.string() +
                              "' 2>'" + err.string() + "'";
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_EQ(read(out), "");
  const std::string actual = read(err);
  const fs::path golden = fs::path(BONDC_SOURCE_DIR) / "tests/scenarios" / (GetParam() + ".err");
  if (std::getenv("BONDC_UPDATE_GOLDEN")) {
    std::ofstream(golden, std::ios::binary) << actual;
    GTEST_SKIP() << "updated " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "missing " << golden << "; run with BONDC_UPDATE_GOLDEN=1";
  EXPECT_EQ(actual, read(golden));
  EXPECT_NE(actual.find("error:"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, BadScenario, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

}  // namespace
