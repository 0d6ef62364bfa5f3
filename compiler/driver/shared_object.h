#pragma once
/// @file
/// Compiling generated C++ into a shared object with the system compiler
/// ($CXX, else c++) against the runtime headers, through the per-user cache
/// of driver/model_cache.h, and loading it: what `bondc simulate` does for
/// a model and `bondc run` for a controller.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace bondc {

/// What to compile: files written into one directory (headers and sources);
/// every name ending in .cpp is compiled, and the directory is on the
/// include path.
struct SharedObjectRequest {
  std::vector<std::pair<std::string, std::string>> files;  ///< name, text
  /// Names the temporary directory (bondc-<purpose>-<pid>) and the error.
  std::string purpose = "simulate";
  bool no_cache = false;
  /// Called before the compiler runs (a cache miss), e.g. to say so.
  std::function<void()> on_compile;
};

/// A shared object loaded with dlopen, closed on destruction.
class SharedLibrary {
 public:
  /// Loads `path`; on failure valid() is false and error() says why.
  explicit SharedLibrary(const std::filesystem::path& path);
  ~SharedLibrary();
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;
  bool valid() const { return handle_ != nullptr; }
  const std::string& error() const { return error_; }
  /// The address of `name`, or null.
  void* symbol(const std::string& name) const;

 private:
  void* handle_ = nullptr;
  std::string error_;
};

/// Compiles the request (or finds it in the cache) and loads it; nullptr
/// with `error` set on failure. Each translation unit's object is cached
/// too, keyed by its text and the request's headers it includes: a
/// request that differs in one file compiles only the units that see it.
/// A failed compilation keeps its sources and
/// `error` says where; otherwise the temporary directory is removed once
/// the object is loaded.
std::unique_ptr<SharedLibrary> load_compiled(const SharedObjectRequest& request, std::string& error);

}  // namespace bondc
