// The rtcheck corpus: every tests/rtcheck/{violations,clean,third_party}/NAME.cpp
// is checked and what bondc-rtcheck prints must equal NAME.err byte for byte.
// A first line "// rtcheck-args: ARGS" adds arguments. Set
// BONDC_UPDATE_GOLDEN=1 to rewrite the .err files after an intended change
// (then review the diff). The goldens name lines of Debian 12's libstdc++
// and Eigen headers, where hazards inside them are found.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_tool.h"

namespace bondc::rtcheck {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string dir;   // violations, clean or third_party
  std::string name;  // file stem
};

// gtest names the parameter in test listings.
void PrintTo(const Case& c, std::ostream* out) { *out << c.dir << "/" << c.name << ".cpp"; }

std::vector<Case> corpus() {
  std::vector<Case> cases;
  for (const char* dir : {"violations", "clean", "third_party"})
    for (const auto& entry : fs::directory_iterator(fs::path(BONDC_SOURCE_DIR) / "tests" / "rtcheck" / dir))
      if (entry.path().extension() == ".cpp") cases.push_back({dir, entry.path().stem().string()});
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.dir + a.name < b.dir + b.name; });
  return cases;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool has_findings(const std::string& out) {
  return out.find(": error: ") != std::string::npos || out.find(": warning: ") != std::string::npos;
}

// What a violation case must show, by the prefix of its name: the category
// it is about (heap_*, exception_*, ...), unverified calls, or suppressions.
void expect_its_category(const std::string& name, const std::string& out) {
  const std::string kind = name.substr(0, name.find('_'));
  if (kind == "unverified") {
    EXPECT_NE(out.find(": note: unverified: "), std::string::npos);
  } else if (kind == "suppressed") {
    EXPECT_EQ(out.find(" 0 suppressed"), std::string::npos);
  } else {
    EXPECT_NE(out.find("[rt-" + kind + "]"), std::string::npos) << "no [rt-" << kind << "] finding";
  }
}

class RtcheckCorpus : public ::testing::TestWithParam<Case> {};

TEST_P(RtcheckCorpus, MatchesGolden) {
  const Case& c = GetParam();
  const std::string file = "tests/rtcheck/" + c.dir + "/" + c.name + ".cpp";
  const fs::path golden = fs::path(BONDC_SOURCE_DIR) / "tests" / "rtcheck" / c.dir / (c.name + ".err");
  std::string source = read(fs::path(BONDC_SOURCE_DIR) / file);
  const std::string directive = "// rtcheck-args: ";
  std::string args;
  if (source.rfind(directive, 0) == 0) {
    // Each word single-quoted: patterns such as bondc::spatial::* stay
    // away from the shell.
    std::istringstream words(source.substr(directive.size(), source.find('\n') - directive.size()));
    for (std::string w; words >> w;) args += " '" + w + "'";
  }
  const testing::ToolRun r = testing::rtcheck(file + args);
  if (std::getenv("BONDC_UPDATE_GOLDEN")) {
    std::ofstream(golden, std::ios::binary) << r.out;
    GTEST_SKIP() << "updated " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "missing golden file " << golden << "; run with BONDC_UPDATE_GOLDEN=1";
  EXPECT_EQ(r.out, read(golden));
  EXPECT_EQ(r.status, has_findings(r.out) ? 1 : 0) << r.out;
  if (c.dir == "clean") {
    EXPECT_FALSE(has_findings(r.out)) << r.out;
  } else if (c.dir == "violations") {
    expect_its_category(c.name, r.out);
  } else {
    EXPECT_NE(r.out.find("construction of dynamic-size"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, RtcheckCorpus, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.dir + "_" + p.param.name; });

}  // namespace
}  // namespace bondc::rtcheck
