#pragma once
/// @file
/// A file code generation writes besides a model's own header and source.

#include <string>

namespace bondc::codegen {

struct GeneratedFile {
  std::string name;  ///< file name in the output directory
  std::string text;
};

}  // namespace bondc::codegen
