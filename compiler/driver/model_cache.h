#pragma once
/// @file
/// The per-user cache of compiled models: `bondc simulate` keys the shared
/// object it compiles by everything that goes into it (the generated
/// sources, the compiler and its flags) and reuses it while that is
/// unchanged, so a repeated run of an unchanged model does not invoke the
/// compiler. Entries live in $XDG_CACHE_HOME/bondc/models (else
/// ~/.cache/bondc/models), one directory per key holding the compiled file
/// (`model.so`, or `NAME.o` for one translation unit of it, so that the
/// controllers of one robot compile its shared robot code once) and
/// `key.txt`, the key's full text: a hash collision is caught by comparing
/// it, never served.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bondc {

/// The cache directory, or nullopt when neither XDG_CACHE_HOME nor HOME
/// names one (the caller then compiles into a temporary directory).
std::optional<std::filesystem::path> model_cache_dir();

/// What one compiled model depends on: the generated sources, the command
/// line, and `identities`: the compiler executable and the headers the
/// sources may include, each by resolved path, size and modification time
/// (file_identity()), so that an upgraded compiler or an edited runtime
/// header misses.
struct ModelCacheKey {
  std::string text;  ///< sources, command line and compiler identity
  std::string hash;  ///< 32 hex digits of a 128-bit FNV-1a of `text`
};
ModelCacheKey model_cache_key(const std::string& sources, const std::string& command_line,
                              const std::string& identities);

/// The identity of generated code, files as (name, text) in order: 32 hex
/// digits of the 128-bit FNV-1a of each name, size and text. What a
/// controller registry entry records of the code compiled into it
/// (bondc/control/controller_abi_export.h).
std::string code_hash(const std::vector<std::pair<std::string, std::string>>& files);

/// The cached file `name` for `key` under `dir`, when an entry with exactly
/// that key text exists.
std::optional<std::filesystem::path> find_cached(const std::filesystem::path& dir, const ModelCacheKey& key,
                                                 const std::string& name);

/// Copies the freshly compiled `file` into the cache under `key`, by its
/// own file name (atomically: a concurrent run sees the entry whole or not
/// at all) and returns its path there; on any file-system error the entry
/// is skipped and `file` is returned as it is.
std::filesystem::path store_cached(const std::filesystem::path& dir, const ModelCacheKey& key,
                                   const std::filesystem::path& file);

/// "resolved-path size mtime" of a file; of every regular file below it,
/// one a line in path order, for a directory; `path` alone when it cannot
/// be read.
std::string file_identity(const std::filesystem::path& path);

/// file_identity() of the executable `name` as found on PATH (or as a path).
std::string executable_identity(const std::string& name);

}  // namespace bondc
