#pragma once
// Golden diagnostics of a command-line tool: the tool run from the source
// tree on every DIR/NAME.toml must print DIR/NAME.err byte for byte on
// stderr, nothing on stdout, and exit with 1. BONDC_UPDATE_GOLDEN=1
// rewrites the .err files (then review the diff). Used as
//   class BadX : public bondc::testing::GoldenCli {};
//   TEST_P(BadX, ...) { check(TOOL, DIR); }
//   INSTANTIATE_TEST_SUITE_P(X, BadX, ::testing::ValuesIn(golden_cases(DIR)), golden_case_name);

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace bondc::testing {

/// The stems of DIR's .toml files (DIR relative to the source root).
inline std::vector<std::string> golden_cases(const std::string& source_root, const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(source_root) / dir))
    if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string golden_case_name(const ::testing::TestParamInfo<std::string>& p) {
  std::string n = p.param;
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

class GoldenCli : public ::testing::TestWithParam<std::string> {
 protected:
  static std::string read(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // Runs `tool DIR/NAME.toml` from `source_root` and compares.
  void check(const std::string& source_root, const std::string& tool, const std::string& dir) {
    namespace fs = std::filesystem;
    const fs::path tmp = fs::temp_directory_path() / ("bondc_golden_" + fs::path(dir).filename().string() + "_" + GetParam());
    fs::create_directories(tmp);
    const fs::path out = tmp / "stdout", err = tmp / "stderr";
    const std::string command = "cd '" + source_root + "' && '" + tool + "' " + dir + "/" + GetParam() + ".toml >'" +
                                out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    EXPECT_EQ(read(out), "");
    const std::string actual = read(err);
    fs::remove_all(tmp);
    const fs::path golden = fs::path(source_root) / dir / (GetParam() + ".err");
    if (std::getenv("BONDC_UPDATE_GOLDEN")) {
      std::ofstream(golden, std::ios::binary) << actual;
      GTEST_SKIP() << "updated " << golden;
    }
    ASSERT_TRUE(fs::exists(golden)) << "missing " << golden << "; run with BONDC_UPDATE_GOLDEN=1";
    EXPECT_EQ(actual, read(golden));
    EXPECT_NE(actual.find("error:"), std::string::npos);
  }
};

}  // namespace bondc::testing
