#pragma once
/// @file
/// Recursive-descent parser for .bg files (grammar: dsl/grammar.ebnf).
/// It recovers at member boundaries (';' and '}') so that one run reports
/// several syntax errors, and it bounds its recursion depth so that no input
/// can exhaust the stack.

#include "parse/ast.h"
#include "parse/lexer.h"

namespace bondc {

/// Limits that keep hostile input from crashing or hanging the parser.
struct ParseLimits {
  int max_nesting = 200;   ///< nested parentheses, brackets and operators
  int max_dimension = 4096;  ///< largest multibond dimension accepted
};

/// Parses `file` into a module. Syntax errors go to `diags`; the returned
/// module holds whatever could be parsed around them.
ast::Module parse_module(const SourceManager& sources, FileId file, DiagnosticEngine& diags,
                         const ParseLimits& limits = {});

}  // namespace bondc
