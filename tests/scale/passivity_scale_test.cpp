// Passivity of multibonds of the documented maximum dimension (4096): the
// structured laws (the same scalar law on every component, a scalar TF
// modulus) are proved per distinct block, in time and memory linear in the
// dimension. Expanded entry by entry, the 4096 model took more than 60 s and
// 1.2 GB (docs/benchmarks.md); the ctest TIMEOUT (60 s) bounds these tests.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "test_support.h"

namespace bondc::testing {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(std::string(BONDC_SOURCE_DIR) + "/" + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The 4096 model with `from` replaced by `to` (empty when `from` is missing).
std::string variant(const std::string& from, const std::string& to) {
  std::string text = read("tests/scale/multibond_4096.bg");
  std::size_t at = text.find(from);
  return at == std::string::npos ? std::string() : text.replace(at, from.size(), to);
}

/// The codes of the passivity findings, and their messages and notes.
std::vector<std::string> finding_codes(const Compilation& c) {
  std::vector<std::string> out;
  for (const Diagnostic& d : c.passivity->findings) out.push_back(d.code);
  return out;
}
std::string finding_text(const Compilation& c) {
  std::string out;
  for (const Diagnostic& d : c.passivity->findings) {
    out += d.message + "\n";
    for (const auto& note : d.notes) out += "  " + note.message + "\n";
  }
  return out;
}

const passivity::Check* check_of(const Compilation& c, passivity::Check::Subject subject, const std::string& element) {
  for (const passivity::Check& k : c.passivity->checks)
    if (k.subject == subject && (k.element < 0 || c.graph->elements[std::size_t(k.element)].name == element)) return &k;
  return nullptr;
}

TEST(PassivityScale, StructuredMultibondOf4096IsProvedPassive) {
  auto c = compile(read("tests/scale/multibond_4096.bg"), Stage::kPassivity, "multibond_4096.bg");
  ASSERT_TRUE(c->ok()) << rendered(*c);
  ASSERT_TRUE(c->passivity);
  EXPECT_EQ(c->passivity->verdict, passivity::Verdict::kPassive) << rendered(*c);
  using S = passivity::Check::Subject;
  // z (mass, spring), v (damper), u (drive): 4 x 4096 port variables.
  const passivity::Check* structure = check_of(*c, S::kPowerContinuity, "");
  ASSERT_NE(structure, nullptr);
  EXPECT_EQ(structure->detail, "Psi + Psi^T = 0 over 16384 port variables");
  const passivity::Check* ph = check_of(*c, S::kPhForm, "");
  ASSERT_NE(ph, nullptr);
  EXPECT_EQ(ph->status, passivity::Status::kProved) << ph->detail;
  for (const char* storage : {"mass", "spring"}) {
    const passivity::Check* s = check_of(*c, S::kStorage, storage);
    ASSERT_NE(s, nullptr) << storage;
    EXPECT_EQ(s->status, passivity::Status::kProved) << storage;
  }
  const passivity::Check* damper = check_of(*c, S::kResistor, "damper");
  ASSERT_NE(damper, nullptr);
  EXPECT_EQ(damper->status, passivity::Status::kProved);
}

// The same laws on every component are decided once; a negative value must
// still be found there.
TEST(PassivityScale, NegativeDamperOn4096ComponentsIsNotProved) {
  auto c = compile(variant("param c: N*s/m = 1   in [0, inf];", "param c: N*s/m = 1   in [-1, 5];"),
                   Stage::kPassivity, "multibond_4096.bg");
  ASSERT_TRUE(c->ok()) << rendered(*c);
  EXPECT_EQ(c->passivity->verdict, passivity::Verdict::kNotProved);
  EXPECT_EQ(finding_codes(*c), std::vector<std::string>{"passivity-negative-resistance"}) << finding_text(*c);
}

// A dense law couples all its components: it is not expanded into 2^n - 1
// minors; the verdict says which limit stopped the proof.
TEST(PassivityScale, DenseCouplingBeyondTheLimitIsNotProvedWithTheLimit) {
  constexpr int n = 12;
  std::string matrix;
  for (int r = 0; r < n; ++r) {
    matrix += r ? ", [" : "[";
    for (int k = 0; k < n; ++k) matrix += std::string(k ? ", " : "") + (r == k ? "2 * c" : "c / 100");
    matrix += "]";
  }
  const std::string N = std::to_string(n);
  auto c = compile("model Dense {\n  param c: N*s/m = 1 in [0, inf];\n  port a[" + N + "]: flow_in;\n  R damper[" + N +
                       "] { e = [" + matrix + "] * f; }\n  bond a -> damper;\n}\n",
                   Stage::kPassivity, "dense.bg");
  ASSERT_TRUE(c->ok()) << rendered(*c);
  EXPECT_EQ(c->passivity->verdict, passivity::Verdict::kNotProved);
  EXPECT_NE(finding_text(*c).find("a coupled block of 12 rows exceeds the 8"), std::string::npos) << finding_text(*c);
}

// A dense energy (every component coupled to every other) has n^2 terms in
// its gradient: an error that says so, not minutes and gigabytes.
TEST(PassivityScale, DenseEnergyOf4096ComponentsIsAnErrorNotAHang) {
  auto c = compile(variant("H = k * dot(x, x) / 2;", "H = k * sum(x)^2 / 2;"), Stage::kPassivity,
                   "multibond_4096.bg");
  EXPECT_EQ(codes(*c), std::vector<std::string>{"invalid-law"});
  EXPECT_NE(rendered(*c).find("couples its 4096 components densely"), std::string::npos) << rendered(*c);
}

}  // namespace
}  // namespace bondc::testing
