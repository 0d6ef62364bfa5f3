#pragma once
/// @file
/// Where bondc's executables find the files they use at run time: relative to
/// their own location, so that an installed prefix can be moved. Installed,
/// the tools are in <prefix>/bin, the runtime headers in <prefix>/include/bondc
/// and the data (plot scripts) in <prefix>/share/bondc; the build tree has the
/// same layout (<build>/compiler, and links <build>/include and
/// <build>/share/bondc/* to the sources, made by runtime/CMakeLists.txt and
/// dexterity/CMakeLists.txt). Header-only: bondc-rtcheck does not link the
/// compiler's library.

#include <filesystem>
#include <system_error>

namespace bondc {

/// The directory of the running executable (/proc/self/exe), empty when it
/// cannot be read.
inline std::filesystem::path executable_dir() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

/// The include directory holding bondc/ (the runtime headers that generated
/// code includes): <executable dir>/../include, with links resolved, so
/// that diagnostics in the build tree name runtime/include/bondc/...
inline std::filesystem::path runtime_include_dir() {
  std::error_code ec;
  const std::filesystem::path dir = executable_dir() / ".." / "include";
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(dir, ec);
  return ec ? dir.lexically_normal() : resolved;
}

/// The directory of bondc's data files: <executable dir>/../share/bondc.
inline std::filesystem::path data_dir() {
  return (executable_dir() / ".." / "share" / "bondc").lexically_normal();
}

}  // namespace bondc
