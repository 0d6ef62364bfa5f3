#include "driver/model_cache.h"

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include "support/read_file.h"

namespace bondc {
namespace {

namespace fs = std::filesystem;

// 128-bit FNV-1a: a directory name, not a guarantee (key.txt is compared).
std::string fnv1a_128(const std::string& text) {
  __extension__ typedef unsigned __int128 u128;  // GCC and Clang
  const u128 prime = (u128{0x0000000001000000ULL} << 64) | 0x000000000000013BULL;
  u128 h = (u128{0x6c62272e07bb0142ULL} << 64) | 0x62b821756295c58dULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= prime;
  }
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(h >> 64),
                static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

std::optional<fs::path> model_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg == '/') return fs::path(xdg) / "bondc" / "models";
  const char* home = std::getenv("HOME");
  if (home && *home == '/') return fs::path(home) / ".cache" / "bondc" / "models";
  return std::nullopt;
}

std::string code_hash(const std::vector<std::pair<std::string, std::string>>& files) {
  std::string text;
  for (const auto& [name, body] : files) text += name + '\n' + std::to_string(body.size()) + '\n' + body;
  return fnv1a_128(text);
}

ModelCacheKey model_cache_key(const std::string& sources, const std::string& command_line,
                              const std::string& identities) {
  ModelCacheKey k;
  k.text = "command: " + command_line + "\n" + identities + "\n" + sources;
  k.hash = fnv1a_128(k.text);
  return k;
}

std::optional<fs::path> find_cached(const fs::path& dir, const ModelCacheKey& key, const std::string& name) {
  const fs::path entry = dir / key.hash;
  std::error_code ec;
  if (!fs::is_regular_file(entry / name, ec) || !fs::is_regular_file(entry / "key.txt", ec)) return std::nullopt;
  // The key's text is stored whole; a larger file than it is a miss.
  const FileText stored = read_regular_file((entry / "key.txt").string(), key.text.size());
  if (stored.text != key.text) return std::nullopt;
  return entry / name;
}

fs::path store_cached(const fs::path& dir, const ModelCacheKey& key, const fs::path& file) {
  const fs::path name = file.filename();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return file;
  // Built beside the entry, then renamed into place: rename() of a
  // directory is atomic, and a concurrent run that got there first wins.
  const fs::path staging = dir / (key.hash + ".tmp" + std::to_string(::getpid()));
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec) return file;
  fs::copy_file(file, staging / name, ec);
  if (!ec) {
    std::ofstream(staging / "key.txt", std::ios::binary) << key.text;
    const fs::path entry = dir / key.hash;
    fs::remove_all(entry, ec);  // a stale entry whose key text differed
    fs::rename(staging, entry, ec);
    if (!ec) return entry / name;
  }
  fs::remove_all(staging, ec);
  if (auto hit = find_cached(dir, key, name.string())) return *hit;
  return file;
}

std::string file_identity(const fs::path& path) {
  std::error_code ec;
  const fs::path real = fs::canonical(path, ec);
  if (ec) return path.string();
  if (fs::is_directory(real, ec)) {
    std::vector<std::string> lines;
    for (auto it = fs::recursive_directory_iterator(real, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (it->is_regular_file(ec)) lines.push_back(file_identity(it->path()));
    std::sort(lines.begin(), lines.end());
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
  }
  auto size = fs::file_size(real, ec);
  if (ec) return real.string();
  auto mtime = fs::last_write_time(real, ec).time_since_epoch().count();
  return real.string() + " " + std::to_string(size) + " " + std::to_string(mtime);
}

std::string executable_identity(const std::string& name) {
  if (name.find('/') != std::string::npos) return file_identity(name);
  if (const char* path = std::getenv("PATH")) {
    std::istringstream dirs(path);
    for (std::string d; std::getline(dirs, d, ':');) {
      fs::path candidate = fs::path(d.empty() ? "." : d) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return file_identity(candidate);
    }
  }
  return name;
}

}  // namespace bondc
