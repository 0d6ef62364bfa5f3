// The per-unit object cache of load_compiled(): two requests that share a
// translation unit compile it once; a change in a header the unit
// includes (directly or through another request header) compiles it again.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "driver/shared_object.h"

namespace {

namespace fs = std::filesystem;

class SharedObjectCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("bondc_object_cache_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "cxx") << "#!/bin/sh\nfor a in \"$@\"; do case $a in *.cpp) echo \"$a\" >> '"
                                << (dir_ / "calls").string() << "';; esac; done\nexec c++ \"$@\"\n";
    fs::permissions(dir_ / "cxx", fs::perms::owner_all);
    ::setenv("CXX", (dir_ / "cxx").c_str(), 1);
    ::setenv("XDG_CACHE_HOME", (dir_ / "cache").c_str(), 1);
  }
  void TearDown() override {
    ::unsetenv("CXX");
    ::unsetenv("XDG_CACHE_HOME");
    fs::remove_all(dir_);
  }
  // The file names of the units compiled since the last call, sorted
  // (they compile in parallel, in either order).
  std::string compiled() {
    std::ifstream in(dir_ / "calls");
    std::set<std::string> units;
    for (std::string line; std::getline(in, line);) units.insert(fs::path(line).filename().string());
    fs::remove(dir_ / "calls");
    std::string names;
    for (const std::string& u : units) names += u + " ";
    return names;
  }
  // `value` of the function `name` in the compiled request.
  int call(const bondc::SharedObjectRequest& request, const char* name) {
    std::string error;
    const auto lib = bondc::load_compiled(request, error);
    EXPECT_TRUE(lib) << error;
    if (!lib) return -1;
    auto* f = reinterpret_cast<int (*)()>(lib->symbol(name));
    EXPECT_NE(f, nullptr) << name;
    return f ? f() : -1;
  }
  fs::path dir_;
};

// shared.cpp sees robot.h through shared.h; a.cpp and b.cpp see neither.
bondc::SharedObjectRequest request(const std::string& own, int robot_size) {
  bondc::SharedObjectRequest r;
  r.purpose = "object-cache-test";
  r.files = {{"robot.h", "constexpr int kSize = " + std::to_string(robot_size) + ";\n"},
             {"shared.h", "#include \"robot.h\"\nint size();\n"},
             {"shared.cpp", "#include \"shared.h\"\nint size() { return kSize; }\n"},
             {own + ".cpp", "int size();\nextern \"C\" int " + own +
                                "() { return 1; }\nextern \"C\" int robot() { return size(); }\n"}};
  return r;
}

TEST_F(SharedObjectCache, SharedUnitsCompileOnceAndRecompileWhenAnIncludedHeaderChanges) {
  EXPECT_EQ(call(request("a", 7), "robot"), 7);
  EXPECT_EQ(compiled(), "a.cpp shared.cpp ");
  EXPECT_EQ(call(request("b", 7), "robot"), 7);
  EXPECT_EQ(compiled(), "b.cpp ");  // shared.cpp's object from the cache
  EXPECT_EQ(call(request("a", 7), "a"), 1);
  EXPECT_EQ(compiled(), "");  // the whole shared object from the cache
  // robot.h reaches shared.cpp only through shared.h: a stale object would
  // still answer 7.
  EXPECT_EQ(call(request("b", 6), "robot"), 6);
  EXPECT_EQ(compiled(), "shared.cpp ");
}

}  // namespace
