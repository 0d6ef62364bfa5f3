// Golden diagnostics: every tests/diagnostics/NAME.bg is compiled and what
// bondc prints must equal NAME.err byte for byte. Set BONDC_UPDATE_GOLDEN=1
// to rewrite the .err files after an intended change (then review the diff).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

#include "test_support.h"

namespace bondc {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> golden_cases() { return testing::bg_files_in("tests/diagnostics"); }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class GoldenDiagnostics : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenDiagnostics, MatchesExpectedOutput) {
  // Paths relative to the source tree, so the output does not depend on
  // where the checkout lives.
  fs::current_path(BONDC_SOURCE_DIR);
  std::string bg = "tests/diagnostics/" + GetParam() + ".bg";
  fs::path err = fs::path("tests/diagnostics") / (GetParam() + ".err");
  // A first line "// golden: --top NAME" selects the analysed model.
  PipelineOptions options;
  options.last = Stage::kEquations;  // through the equation pass
  std::string source = read(bg);
  const std::string directive = "// golden: --top ";
  if (source.rfind(directive, 0) == 0) options.top = source.substr(directive.size(), source.find('\n') - directive.size());
  Compilation c(20);
  run_pipeline(c, bg, options);
  std::string actual = testing::rendered(c);
  if (std::getenv("BONDC_UPDATE_GOLDEN")) {
    std::ofstream(err, std::ios::binary) << actual;
    GTEST_SKIP() << "updated " << err;
  }
  ASSERT_TRUE(fs::exists(err)) << "missing golden file " << err << "; run with BONDC_UPDATE_GOLDEN=1";
  EXPECT_EQ(actual, read(err));
  // Each golden file tests a diagnostic: it must report something.
  EXPECT_FALSE(actual.empty());
}

INSTANTIATE_TEST_SUITE_P(Diagnostics, GoldenDiagnostics, ::testing::ValuesIn(golden_cases()),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// Every diagnostic code the compiler can emit has at least one golden case.
TEST(GoldenDiagnosticsCoverage, EveryCodeHasAGoldenFile) {
  std::set<std::string> covered;
  for (const std::string& name : golden_cases()) {
    std::string text = read(fs::path(BONDC_SOURCE_DIR) / "tests" / "diagnostics" / (name + ".err"));
    for (std::size_t pos = text.find(" ["); pos != std::string::npos; pos = text.find(" [", pos + 1)) {
      std::size_t end = text.find("]\n", pos);
      if (end != std::string::npos) covered.insert(text.substr(pos + 2, end - pos - 2));
    }
  }
  // Grep the compiler's sources for every code it reports.
  std::set<std::string> codes;
  for (const auto& entry : fs::recursive_directory_iterator(fs::path(BONDC_SOURCE_DIR) / "compiler")) {
    if (entry.path().extension() != ".cpp") continue;
    std::string src = read(entry.path());
    for (const char* call : {".error(\"", ".warning(\""}) {
      for (std::size_t pos = src.find(call); pos != std::string::npos; pos = src.find(call, pos + 1)) {
        std::size_t begin = pos + std::string(call).size();
        codes.insert(src.substr(begin, src.find('"', begin) - begin));
      }
    }
  }
  codes.erase("file-not-found");  // needs a missing root file: covered by the CLI tests
  for (const std::string& code : codes) EXPECT_TRUE(covered.count(code)) << "no golden test for [" << code << "]";
}

}  // namespace
}  // namespace bondc
