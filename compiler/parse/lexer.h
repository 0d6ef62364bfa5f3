#pragma once
/// @file
/// Turns one source file into tokens. Linear in the input, no recursion, no
/// allocation per token (tokens are views into the file's buffer).

#include "parse/token.h"
#include "support/diagnostics.h"

namespace bondc {

class Lexer {
 public:
  Lexer(const SourceManager& sources, FileId file, DiagnosticEngine& diags);
  /// Returns the next token; kEnd forever at the end of the file.
  Token next();

 private:
  void skip_trivia();
  Token make(TokenKind kind, std::uint32_t begin, std::uint32_t end) const;
  Token lex_number(std::uint32_t begin);

  std::string_view text_;
  FileId file_;
  DiagnosticEngine& diags_;
  std::uint32_t pos_ = 0;
};

}  // namespace bondc
