// Every bundled model in models/bondgraphs/ checks without errors and its
// causality matches the outcome its header promises:
//   // expect: causality integral=N derivative=N algebraic-loops=N conflicts=0
//   // expect: derivative: elem1, elem2

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "test_support.h"

namespace bondc {
namespace {

namespace fs = std::filesystem;


struct Expectation {
  int integral = -1, derivative = -1, loops = -1, conflicts = -1;
  std::set<std::string> derivative_names;
};

Expectation read_expectation(const fs::path& file) {
  std::ifstream in(file);
  Expectation e;
  std::regex counts(R"(^// expect: causality integral=(\d+) derivative=(\d+) algebraic-loops=(\d+) conflicts=(\d+))");
  std::regex derivative(R"(^// expect: derivative: (.*)$)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, counts)) {
      e.integral = std::stoi(m[1]);
      e.derivative = std::stoi(m[2]);
      e.loops = std::stoi(m[3]);
      e.conflicts = std::stoi(m[4]);
    } else if (std::regex_search(line, m, derivative)) {
      std::string list = m[1];
      std::regex item(R"([A-Za-z_][A-Za-z0-9_.]*)");
      for (auto it = std::sregex_iterator(list.begin(), list.end(), item); it != std::sregex_iterator(); ++it)
        e.derivative_names.insert(it->str());
    }
  }
  return e;
}

class BundledModel : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledModel, CausalityMatchesItsHeader) {
  fs::path file = fs::path(BONDC_SOURCE_DIR) / "models" / "bondgraphs" / (GetParam() + ".bg");
  Expectation want = read_expectation(file);
  ASSERT_GE(want.integral, 0) << file << " has no '// expect: causality ...' line";
  Compilation c(0);
  run_pipeline(c, file.string(), {});
  ASSERT_TRUE(c.ok()) << testing::rendered(c);
  ASSERT_TRUE(c.causality);
  const Causality& k = *c.causality;
  EXPECT_EQ(int(k.integral.size()), want.integral);
  EXPECT_EQ(int(k.derivative.size()), want.derivative);
  EXPECT_EQ(int(k.algebraic_loops.size()), want.loops);
  EXPECT_EQ(k.conflicts, want.conflicts);
  std::set<std::string> got;
  for (int e : k.derivative) got.insert(c.graph->elements[std::size_t(e)].name);
  EXPECT_EQ(got, want.derivative_names);
  // Warnings are only the expected ones (derivative causality, loops).
  for (const Diagnostic& d : c.diags.diagnostics())
    EXPECT_TRUE(d.code == "derivative-causality" || d.code == "algebraic-loop") << testing::rendered(c);
}

INSTANTIATE_TEST_SUITE_P(Models, BundledModel, ::testing::ValuesIn(testing::bundled_models()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return testing::test_name(p.param); });

}  // namespace
}  // namespace bondc
