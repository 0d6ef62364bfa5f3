#pragma once
/// @file
/// The command line of bondc-rtcheck:
/// `bondc-rtcheck FILE... [--entry NAME...] [-p DIR] [-j N] [-- COMPILER-ARGS]`.

#include <optional>
#include <string>
#include <vector>

namespace bondc::rtcheck {

/// The entry points checked when none are named.
inline const std::vector<std::string> kDefaultEntries = {"step", "derivatives", "outputs"};

struct Options {
  std::vector<std::string> files;
  /// Entry-point patterns (entry_pattern.h); kDefaultEntries if none given.
  std::vector<std::string> entries;
  /// A directory with compile_commands.json (-p), or empty.
  std::string database_dir;
  /// Everything after "--", appended to the compiler arguments.
  std::vector<std::string> compiler_args;
  /// Files checked at once (-j N); 0: one per hardware thread.
  unsigned jobs = 0;
  bool help = false;
};

/// Parses the arguments after the program name into `options`; returns a
/// message for the user when they are wrong. An argument after --entry is
/// an entry name unless it starts with '-' or contains '/' or '.' (a file).
std::optional<std::string> parse_options(const std::vector<std::string>& args, Options& options);

}  // namespace bondc::rtcheck
