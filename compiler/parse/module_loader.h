#pragma once
/// @file
/// Reads a root .bg file and, transitively, every file it imports. Import
/// paths are relative to the importing file; each file is parsed once, and a
/// cycle of imports is an error naming the whole chain.

#include <string>
#include <vector>

#include "parse/ast.h"
#include "parse/parser.h"

namespace bondc {

struct LoadedProgram {
  std::vector<ast::Module> modules;  ///< imports before the files that import them
  int root = -1;                     ///< index of the root file's module; -1 if unreadable
};

/// Loads `path` and its imports. Unreadable files and cycles are reported to
/// `diags`; everything that could be read is returned.
LoadedProgram load_program(const std::string& path, SourceManager& sources, DiagnosticEngine& diags,
                           const ParseLimits& limits = {});

/// Same, for an in-memory root buffer (tests and the fuzzer); imports are
/// still read from disk relative to `display_path`.
LoadedProgram load_program_from_text(const std::string& display_path, std::string text,
                                     SourceManager& sources, DiagnosticEngine& diags,
                                     const ParseLimits& limits = {});

}  // namespace bondc
