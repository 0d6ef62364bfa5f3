#pragma once
/// @file
/// Tokens of the bondc language. Keywords are contextual (recognised by the
/// parser from identifier text), so that `C`, `R` or `H` stay usable as
/// parameter names and unit symbols.

#include <string_view>

#include "support/source_manager.h"

namespace bondc {

enum class TokenKind {
  kEnd,         // end of file
  kIdentifier,
  kNumber,
  kString,      // text excludes the quotes
  kLBrace, kRBrace, kLParen, kRParen, kLBracket, kRBracket,
  kSemicolon, kColon, kComma, kDot, kArrow,
  kPlus, kMinus, kStar, kSlash, kCaret, kEqual,
  kInvalid,     // a byte that starts no token; the lexer has reported it
};

struct Token {
  TokenKind kind = TokenKind::kEnd;
  std::string_view text;  ///< view into the SourceManager's buffer
  SourceRange range;
  bool malformed = false;  ///< e.g. an unterminated string; already reported
  bool is(TokenKind k) const { return kind == k; }
  bool is_identifier(std::string_view word) const {
    return kind == TokenKind::kIdentifier && text == word;
  }
};

/// Human-readable spelling of a token kind for "expected ..." messages.
const char* token_kind_name(TokenKind kind);

}  // namespace bondc
