#pragma once
/// @file
/// Runs rtcheck over files with Clang's libtooling: parses each translation
/// unit, finds its entry points, builds and analyses its call graph, and
/// collects suppression comments.

#include <string>
#include <vector>

#include "rtcheck/options.h"
#include "rtcheck/report.h"

namespace bondc::rtcheck {

/// An entry point that is an uninstantiated template (not checked).
struct TemplateEntry {
  Location where;
  std::string name;
};

/// What a run saw, beyond the findings.
struct RunStats {
  int entries = 0;    ///< entry points checked, over all files
  int functions = 0;  ///< functions walked, over all files
  /// Files in which no pattern selected a function (they were not checked).
  std::vector<std::string> files_without_entries;
  /// Their selected functions that are uninstantiated templates.
  std::vector<TemplateEntry> template_entries;
  bool compile_errors = false;  ///< some file did not compile
  std::string compiler_output;  ///< the compiler's errors, file by file
  std::string database_error;   ///< -p DIR had no usable compile_commands.json
};

/// Checks every file of `options`, several at once (options.jobs); findings
/// and suppressions go to `report`, in the order of the files whatever the
/// order in which they finish.
RunStats check_files(const Options& options, Report& report);

}  // namespace bondc::rtcheck
