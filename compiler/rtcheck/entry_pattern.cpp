#include "rtcheck/entry_pattern.h"

#include <cstddef>

namespace bondc::rtcheck {

namespace {

// Glob with `*` only; iterative with one backtracking point, so linear in
// practice.
bool glob(std::string_view p, std::string_view s) {
  std::size_t pi = 0, si = 0, star = std::string_view::npos, mark = 0;
  while (si < s.size()) {
    if (pi < p.size() && p[pi] == '*') {
      star = pi++;
      mark = si;
    } else if (pi < p.size() && p[pi] == s[si]) {
      ++pi;
      ++si;
    } else if (star != std::string_view::npos) {
      pi = star + 1;
      si = ++mark;
    } else {
      return false;
    }
  }
  while (pi < p.size() && p[pi] == '*') ++pi;
  return pi == p.size();
}

}  // namespace

bool matches_entry(std::string_view pattern, std::string_view name) {
  for (std::size_t start = 0;;) {
    if (glob(pattern, name.substr(start))) return true;
    std::size_t sep = name.find("::", start);
    if (sep == std::string_view::npos) return false;
    start = sep + 2;
  }
}

}  // namespace bondc::rtcheck
