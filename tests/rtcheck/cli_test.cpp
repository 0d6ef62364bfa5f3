// The command line of bondc-rtcheck and of `bondc rtcheck`: exit codes
// (0 no findings, 1 findings, 2 usage), files without entry points,
// compiler arguments, compilation databases.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_tool.h"

namespace bondc::rtcheck {
namespace {

namespace fs = std::filesystem;
using testing::rtcheck;
using testing::run;
using testing::ToolRun;

// A scratch directory for one test, removed afterwards.
class Scratch {
 public:
  Scratch() : dir_(fs::temp_directory_path() / ("rtcheck-" + std::to_string(::getpid()) + "-" + name())) {
    fs::create_directories(dir_);
  }
  ~Scratch() { fs::remove_all(dir_); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  std::string write(const std::string& file, const std::string& text) const {
    std::ofstream(dir_ / file) << text;
    return (dir_ / file).string();
  }
  const fs::path& dir() const { return dir_; }

 private:
  static std::string name() { return ::testing::UnitTest::GetInstance()->current_test_info()->name(); }
  fs::path dir_;
};

TEST(RtcheckCli, UsageErrorsExitWithTwo) {
  ToolRun none = rtcheck("");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.out.find("bondc-rtcheck: error: no input files"), std::string::npos) << none.out;
  EXPECT_EQ(rtcheck("--bogus tests/rtcheck/violations/heap_new.cpp").status, 2);
  EXPECT_EQ(rtcheck("tests/rtcheck/violations/heap_new.cpp --entry").status, 2);
  EXPECT_EQ(rtcheck("tests/rtcheck/violations/heap_new.cpp -p").status, 2);
  ToolRun missing = rtcheck("tests/rtcheck/no_such_file.cpp");
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.out.find("no such file: 'tests/rtcheck/no_such_file.cpp'"), std::string::npos) << missing.out;
}

TEST(RtcheckCli, Help) {
  ToolRun r = rtcheck("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("usage: bondc-rtcheck FILE...", 0), 0u) << r.out;
}

TEST(RtcheckCli, FileWithoutEntryPointIsAUsageError) {
  ToolRun r = rtcheck("tests/rtcheck/clean/spatial_runtime.cpp");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("error: no entry point in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(looked for step, derivatives, outputs); name them with --entry"), std::string::npos);
}

TEST(RtcheckCli, UninstantiatedTemplateEntryIsNamed) {
  ToolRun r = rtcheck("runtime/include/bondc/control/joint_pd_gravity.h");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("runtime/include/bondc/control/joint_pd_gravity.h:32:8: note: "
                       "'bondc::control::JointPdGravity::step' is a template: rtcheck checks its instantiations"),
            std::string::npos)
      << r.out;
}

TEST(RtcheckCli, EntryNamesSelectFunctions) {
  Scratch s;
  std::string file = s.write("entries.cpp",
                             "#include <cstdlib>\n"
                             "namespace a { void tick() { std::free(nullptr); } }\n"
                             "struct B { void tick() {} void step() {} };\n");
  ToolRun qualified = rtcheck("'" + file + "' --entry a::tick");
  EXPECT_EQ(qualified.status, 1) << qualified.out;
  EXPECT_NE(qualified.out.find("1 entry point, 1 function checked: 1 error"), std::string::npos) << qualified.out;
  ToolRun both = rtcheck("--entry tick '" + file + "'");
  EXPECT_NE(both.out.find("2 entry points"), std::string::npos) << both.out;
  ToolRun method = rtcheck("'" + file + "' --entry=B::tick");
  EXPECT_EQ(method.status, 0) << method.out;
  ToolRun glob = rtcheck("'" + file + "' --entry 'B::*'");
  EXPECT_NE(glob.out.find("2 entry points, 2 functions checked: 0 errors"), std::string::npos) << glob.out;
}

TEST(RtcheckCli, CompilerArgumentsAfterDoubleDash) {
  Scratch s;
  std::string file = s.write("define.cpp",
                             "#ifdef WITH_LOG\n#include <cstdio>\n#endif\n"
                             "void step() {\n#ifdef WITH_LOG\n  std::puts(\"x\");\n#endif\n}\n");
  EXPECT_EQ(rtcheck("'" + file + "'").status, 0);
  ToolRun r = rtcheck("'" + file + "' -- -DWITH_LOG");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("error: blocking call: call to 'puts' (file I/O) [rt-blocking]"), std::string::npos) << r.out;
}

TEST(RtcheckCli, CompileErrorsExitWithOne) {
  Scratch s;
  std::string file = s.write("broken.cpp", "void step() { undeclared(); }\n");
  ToolRun r = rtcheck("'" + file + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("use of undeclared identifier 'undeclared'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bondc-rtcheck: error: some files do not compile; they were not checked"), std::string::npos);
}

TEST(RtcheckCli, CompilationDatabase) {
  Scratch s;
  std::string file = s.write("db.cpp", "void step() {\n#ifdef FROM_DATABASE\n  throw 1;\n#endif\n}\n");
  s.write("compile_commands.json", "[{\"directory\": \"" + s.dir().string() + "\", \"file\": \"" + file +
                                       "\", \"command\": \"c++ -std=c++20 -DFROM_DATABASE -c " + file + "\"}]\n");
  ToolRun r = rtcheck("-p '" + s.dir().string() + "' '" + file + "'");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("error: exception: 'throw' expression [rt-exception]"), std::string::npos) << r.out;
  EXPECT_EQ(rtcheck("-p '" + (s.dir() / "none").string() + "' '" + file + "'").status, 2);
}

TEST(RtcheckCli, FindingsOfASharedHeaderAreReportedOnce) {
  Scratch s;
  s.write("shared.h", "#include <cstdlib>\ninline void step() { std::free(nullptr); }\n");
  std::string a = s.write("a.cpp", "#include \"shared.h\"\n");
  std::string b = s.write("b.cpp", "#include \"shared.h\"\n");
  ToolRun r = rtcheck("'" + a + "' '" + b + "'");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("2 entry points, 2 functions checked: 1 error,"), std::string::npos) << r.out;
}

TEST(BondcRtcheck, RunsTheSiblingTool) {
  ToolRun help = run(std::string("'") + BONDC_EXE + "' rtcheck --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out.rfind("usage: bondc-rtcheck", 0), 0u) << help.out;
  ToolRun r = run(std::string("'") + BONDC_EXE + "' rtcheck tests/rtcheck/violations/heap_new.cpp");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, testing::rtcheck("tests/rtcheck/violations/heap_new.cpp").out);
  EXPECT_NE(run(std::string("'") + BONDC_EXE + "' --help").out.find("  rtcheck FILE..."), std::string::npos);
}

TEST(BondcRtcheck, MissingToolIsAUsageError) {
  Scratch s;
  fs::copy_file(BONDC_EXE, s.dir() / "bondc");
  ToolRun r = run("'" + (s.dir() / "bondc").string() + "' rtcheck tests/rtcheck/violations/heap_new.cpp");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("bondc: error: 'rtcheck' needs bondc-rtcheck next to bondc"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace bondc::rtcheck
