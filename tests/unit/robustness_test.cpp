// Malformed input of every kind goes through the whole pipeline without a
// crash or a hang, and yields errors rather than silence. (The fuzzer
// explores the same space at random; these are the named cases.)

#include <gtest/gtest.h>

#include <string>

#include "test_support.h"

namespace bondc {
namespace {

// As the command line runs: at most 20 errors.
std::unique_ptr<Compilation> compile(const std::string& text) {
  return testing::compile(text, Stage::kCausality, "test.bg", 20);
}

TEST(Robustness, TenMegabyteLineOfGarbage) {
  std::string line;
  line.reserve(10u << 20);
  for (std::size_t i = 0; line.size() < (10u << 20); ++i) line.push_back(static_cast<char>(1 + (i * 131) % 250));
  auto c = compile(line);
  EXPECT_TRUE(c->diags.has_errors());
  // The printed snippet is a window, not the 10 MB line.
  EXPECT_LT(testing::rendered(*c).size(), 20000u);
}

TEST(Robustness, TenMegabyteLineOfValidTokens) {
  std::string text = "model M { param k: N/m = 1; ";
  while (text.size() < (10u << 20)) text += "0 j" + std::to_string(text.size()) + "; ";
  text += "}";
  auto c = compile(text);
  // Every junction is unconnected: errors up to the limit, then a stop.
  EXPECT_TRUE(c->diags.limit_reached());
}

TEST(Robustness, DeeplyNestedBracesAndBrackets) {
  auto braces = compile("model M { " + std::string(1000000, '{') + " }");
  EXPECT_TRUE(braces->diags.has_errors());
  auto brackets = compile("model M { R r { e = " + std::string(1000000, '[') + "; } }");
  EXPECT_TRUE(brackets->diags.has_errors());
  auto unary = compile("model M { R r { e = " + std::string(1000000, '-') + "f; } }");
  EXPECT_TRUE(unary->diags.has_errors());
  auto units = compile("model M { param k: " + std::string(1000000, '(') + "m = 1; }");
  EXPECT_TRUE(units->diags.has_errors());
}

TEST(Robustness, NulBytesAndTruncation) {
  std::string text = "model M {\n  0 j;\n  1 k;\n  bond j -> k;\n}\n";
  for (std::size_t cut = 0; cut < text.size(); ++cut) {
    auto c = compile(text.substr(0, cut));
    (void)c;  // every prefix must simply finish
  }
  std::string nul = text;
  nul[12] = '\0';
  EXPECT_TRUE(compile(nul)->diags.has_errors());
}

TEST(Robustness, ManySubmodelInstancesStayLinear) {
  std::string text = "model Cell { param k: N/m = 1; port a; C s { state x: m; H = 0.5*k*x^2; } bond a -> s; }\n"
                     "model Top { input v: m/s; Sf drive { f = v; } 1 j; bond drive -> j;\n";
  for (int i = 0; i < 5000; ++i) text += "Cell c" + std::to_string(i) + "; bond j -> c" + std::to_string(i) + ".a;\n";
  text += "}\n";
  auto c = testing::compile(text);
  ASSERT_TRUE(c->ok()) << testing::rendered(*c).substr(0, 2000);
  EXPECT_EQ(c->graph->elements.size(), 5002u);
  // The flow source sets the common flow: every spring integrates it.
  EXPECT_EQ(c->causality->integral.size(), 5000u);
  EXPECT_TRUE(c->causality->derivative.empty());
}

}  // namespace
}  // namespace bondc
