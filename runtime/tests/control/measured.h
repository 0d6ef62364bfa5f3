#pragma once
// Measured errors in the test's XML output.

#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace bondc::control::test {

// Records a measured error in the test's XML output (--gtest_output=xml),
// in scientific notation, so that docs can quote it.
inline void record(const std::string& name, double value) {
  std::ostringstream os;
  os.precision(3);
  os << std::scientific << value;
  ::testing::Test::RecordProperty(name, os.str());
}

}  // namespace bondc::control::test
