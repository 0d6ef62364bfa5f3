#pragma once
// The .bg files of a folder of the source tree: the parameters of the
// file-driven test suites.

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace bondc::testing {

/// The stems of the .bg files directly in `dir` (relative to the source
/// tree, BONDC_SOURCE_DIR), sorted.
inline std::vector<std::string> bg_files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(BONDC_SOURCE_DIR) / dir))
    if (entry.path().extension() == ".bg") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace bondc::testing
