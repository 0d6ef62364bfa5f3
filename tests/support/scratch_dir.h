#pragma once
// A test program's own folder under the system's temporary directory, for
// the files its runs write: removed after the last test when every test
// passed, kept (and named) after a failure, for a look at what the runs
// wrote.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace bondc::testing {

class ScratchDir : public ::testing::Environment {
 public:
  /// TMPDIR/<stem>_<pid>, made empty before the first test (not when the
  /// program only lists its tests).
  explicit ScratchDir(const std::string& stem)
      : dir_(std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()))) {}
  const std::filesystem::path& path() const { return dir_; }
  void SetUp() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    std::filesystem::create_directories(dir_, ec);
  }
  void TearDown() override {
    if (::testing::UnitTest::GetInstance()->Failed()) {
      std::fprintf(stderr, "the runs' files are kept in %s\n", dir_.c_str());
      return;
    }
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

 private:
  std::filesystem::path dir_;
};

/// Registers a ScratchDir with GoogleTest (which owns it); call it once,
/// before the tests run (from a namespace-scope initialiser).
inline const ScratchDir& scratch_dir(const std::string& stem) {
  return *static_cast<const ScratchDir*>(::testing::AddGlobalTestEnvironment(new ScratchDir(stem)));
}

}  // namespace bondc::testing
