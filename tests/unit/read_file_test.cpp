// read_regular_file() turns every file that is not a small regular file into
// a message: a directory, a device, a FIFO, a missing file, a file too large.

#include "support/read_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace bondc {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("bondc_read_file_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(ReadRegularFile, ReadsASmallFile) {
  const fs::path p = scratch("small.txt");
  std::ofstream(p) << "hello\n";
  const FileText r = read_regular_file(p.string(), 6);
  ASSERT_TRUE(r.text) << r.error;
  EXPECT_EQ(*r.text, "hello\n");
}

TEST(ReadRegularFile, RefusesWhatIsNoRegularFile) {
  EXPECT_EQ(read_regular_file(fs::temp_directory_path().string(), 1024).error, "it is a directory, not a file");
  EXPECT_EQ(read_regular_file("/dev/zero", 1024).error, "not a regular file (a device, a FIFO or a socket)");
  const fs::path fifo = scratch("fifo");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Without a writer: must not block.
  EXPECT_EQ(read_regular_file(fifo.string(), 1024).error, "not a regular file (a device, a FIFO or a socket)");
  EXPECT_EQ(read_regular_file("/nonexistent/file.bg", 1024).error, "No such file or directory");
}

TEST(ReadRegularFile, RefusesFilesOverTheLimit) {
  const fs::path p = scratch("large.txt");
  std::ofstream(p) << std::string(2049, 'x');
  EXPECT_EQ(read_regular_file(p.string(), 2048).error, "the file is larger than 2 KiB");
  EXPECT_TRUE(read_regular_file(p.string(), 2049).text);
  // /proc files report size 0: the bound holds on what is read.
  EXPECT_EQ(read_regular_file("/proc/self/maps", 4).error, "the file is larger than 4 bytes");
}

}  // namespace
}  // namespace bondc
