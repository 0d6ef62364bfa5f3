// Passivity verdicts on whole models:
//  - golden outputs: every tests/passivity/NAME.bg is verified and what
//    `bondc passivity` prints must equal NAME.out (and NAME.json, when there
//    is one) byte for byte; BONDC_UPDATE_GOLDEN=1 rewrites them. Each file
//    states its verdict and the finding codes it demonstrates:
//      // expect: passivity VERDICT CODE...
//  - every finding code the verifier can report has such a model, except the
//    two that no .bg file can produce (see kUnreachable);
//  - every bundled model gets the verdict its header states
//    (`// expect: passivity VERDICT`), `passive` when it states none.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "emit/passivity_report.h"
#include "test_support.h"

namespace bondc {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Expected {
  std::string verdict;
  std::set<std::string> codes;
};

std::optional<Expected> expected(const fs::path& file) {
  std::ifstream in(file);
  std::regex line(R"(^// expect: passivity ([a-z-]+)(.*)$)");
  std::string text;
  std::smatch m;
  while (std::getline(in, text)) {
    if (!std::regex_search(text, m, line)) continue;
    Expected e{m[1], {}};
    std::istringstream rest(m[2].str());
    for (std::string code; rest >> code;) e.codes.insert(code);
    return e;
  }
  return std::nullopt;
}

std::unique_ptr<Compilation> verify(const fs::path& file) {
  auto c = std::make_unique<Compilation>(0);
  PipelineOptions options;
  options.last = Stage::kPassivity;
  run_pipeline(*c, file.string(), options);
  return c;
}

class GoldenPassivity : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenPassivity, MatchesExpectedOutput) {
  fs::current_path(BONDC_SOURCE_DIR);  // paths in the output relative to the tree
  fs::path bg = fs::path("tests/passivity") / (GetParam() + ".bg");
  auto want = expected(bg);
  ASSERT_TRUE(want) << bg << " has no '// expect: passivity ...' line";
  auto c = verify(bg);
  ASSERT_TRUE(c->ok() && c->passivity) << testing::rendered(*c);
  const passivity::Report& report = *c->passivity;
  EXPECT_EQ(passivity::verdict_name(report.verdict), want->verdict);
  std::set<std::string> got;
  for (const Diagnostic& d : report.findings) got.insert(d.code);
  EXPECT_EQ(got, want->codes);

  std::ostringstream text, json;
  write_passivity_text(text, c->sources, *c->graph, *c->equations, report);
  write_passivity_json(json, c->sources, *c->graph, *c->equations, report);
  for (const auto& [ext, actual] : {std::pair{".out", text.str()}, {".json", json.str()}}) {
    fs::path golden = fs::path("tests/passivity") / (GetParam() + ext);
    if (ext == std::string(".json") && !fs::exists(golden)) continue;
    if (std::getenv("BONDC_UPDATE_GOLDEN")) {
      std::ofstream(golden, std::ios::binary) << actual;
      continue;
    }
    ASSERT_TRUE(fs::exists(golden)) << "missing golden file " << golden << "; run with BONDC_UPDATE_GOLDEN=1";
    EXPECT_EQ(actual, read(golden)) << golden;
  }
  if (std::getenv("BONDC_UPDATE_GOLDEN")) GTEST_SKIP() << "updated the golden files of " << bg;
}

INSTANTIATE_TEST_SUITE_P(Passivity, GoldenPassivity, ::testing::ValuesIn(testing::bg_files_in("tests/passivity")),
                         [](const ::testing::TestParamInfo<std::string>& p) {
                           std::string n = p.param;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// Findings no model can produce: the pH form is derived from the same
// Dirac structure as the power-continuity check, which a model fails only
// through a NullspaceProjection (reported at the element, then not here).
// tests/unit/passivity_test.cpp feeds it broken equations instead.
const std::set<std::string> kUnreachable = {"passivity-ph-form"};

// The verdict a bundled model's header states (`// expect: passivity VERDICT
// CODE...`, default passive), and warnings only where it names them (a model
// that shows what is not passive, e.g. nullspace projection).
void expect_header_verdict(const fs::path& file, const passivity::Report& report) {
  const Expected want = expected(file).value_or(Expected{"passive", {}});
  EXPECT_EQ(passivity::verdict_name(report.verdict), want.verdict) << file;
  for (const Diagnostic& d : report.findings) {
    if (d.severity == Severity::Warning) {
      EXPECT_TRUE(want.codes.count(d.code)) << file << ": " << d.code << ": " << d.message;
    }
  }
}

// The bundled controllers' verdicts, whole: tests/passivity/controllers/
// NAME.json is what `bondc passivity --json` prints for
// models/bondgraphs/controllers/NAME.bg.
class ControllerPassivity : public ::testing::TestWithParam<std::string> {};

TEST_P(ControllerPassivity, MatchesGoldenJson) {
  fs::current_path(BONDC_SOURCE_DIR);
  const fs::path file = fs::path("models/bondgraphs/controllers") / (GetParam() + ".bg");
  auto c = verify(file);
  ASSERT_TRUE(c->ok() && c->passivity) << testing::rendered(*c);
  expect_header_verdict(file, *c->passivity);
  std::ostringstream json;
  write_passivity_json(json, c->sources, *c->graph, *c->equations, *c->passivity);
  fs::path golden = fs::path("tests/passivity/controllers") / (GetParam() + ".json");
  if (std::getenv("BONDC_UPDATE_GOLDEN")) {
    fs::create_directories(golden.parent_path());
    std::ofstream(golden, std::ios::binary) << json.str();
    GTEST_SKIP() << "updated " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << "missing golden file " << golden << "; run with BONDC_UPDATE_GOLDEN=1";
  EXPECT_EQ(json.str(), read(golden)) << golden;
}

INSTANTIATE_TEST_SUITE_P(Controllers, ControllerPassivity,
                         ::testing::ValuesIn(testing::bg_files_in("models/bondgraphs/controllers")));

TEST(GoldenPassivityCoverage, EveryFindingCodeHasAModel) {
  std::set<std::string> covered;
  for (const std::string& name : testing::bg_files_in("tests/passivity"))
    if (auto e = expected(fs::path(BONDC_SOURCE_DIR) / "tests" / "passivity" / (name + ".bg")))
      covered.insert(e->codes.begin(), e->codes.end());
  std::set<std::string> codes;
  for (const auto& entry : fs::directory_iterator(fs::path(BONDC_SOURCE_DIR) / "compiler" / "passivity")) {
    if (entry.path().extension() != ".cpp") continue;
    std::string src = read(entry.path());
    for (const char* call : {"obstacle(\"", "remark(\""})
      for (std::size_t pos = src.find(call); pos != std::string::npos; pos = src.find(call, pos + 1)) {
        std::size_t begin = pos + std::string(call).size();
        codes.insert(src.substr(begin, src.find('"', begin) - begin));
      }
  }
  EXPECT_GE(codes.size(), 10u);  // the grep found the calls
  for (const std::string& code : codes)
    EXPECT_TRUE(covered.count(code) || kUnreachable.count(code)) << "no model in tests/passivity for [" << code << "]";
}

// A robot's energy is bounded below with revolute joints only: a prismatic
// joint (whose limits the model does not enforce) lets U_g fall without bound.
TEST(RobotPassivity, PrismaticJointUnderGravityIsNotProved) {
  auto c = testing::compile(R"(model M {
    robot arm = urdf("validation/tests/data/mixed_joints.urdf");
  })", Stage::kPassivity);
  ASSERT_TRUE(c->passivity) << testing::rendered(*c);
  EXPECT_EQ(passivity::verdict_name(c->passivity->verdict), std::string("not-proved"));
  bool named = false;
  for (const Diagnostic& d : c->passivity->findings)
    named = named || (d.code == "passivity-unbounded-storage" &&
                      d.message.find("gravitational energy of robot 'arm'") != std::string::npos);
  EXPECT_TRUE(named) << testing::rendered(*c);
}

TEST(RobotPassivity, PrismaticJointWithoutGravityIsPassive) {
  auto c = testing::compile(R"(model M {
    robot arm = urdf("validation/tests/data/mixed_joints.urdf") { gravity = [0, 0, 0]; }
  })", Stage::kPassivity);
  ASSERT_TRUE(c->passivity) << testing::rendered(*c);
  EXPECT_EQ(passivity::verdict_name(c->passivity->verdict), std::string("passive"));
}

class BundledModelPassivity : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledModelPassivity, GetsTheVerdictOfItsHeader) {
  fs::path file = fs::path(BONDC_SOURCE_DIR) / "models" / "bondgraphs" / (GetParam() + ".bg");
  auto c = verify(file);
  ASSERT_TRUE(c->ok() && c->passivity) << testing::rendered(*c);
  expect_header_verdict(file, *c->passivity);
}

// The controllers' headers are checked by ControllerPassivity, with the
// same verification (the longest of the front end's: not twice).
std::vector<std::string> models_but_controllers() {
  std::vector<std::string> out;
  for (const std::string& m : testing::bundled_models())
    if (m.rfind("controllers/", 0) != 0) out.push_back(m);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Models, BundledModelPassivity, ::testing::ValuesIn(models_but_controllers()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return testing::test_name(p.param); });

}  // namespace
}  // namespace bondc
