#pragma once
// The tokens of bondc's small line-oriented input files (joint coordinates,
// tasks): identifiers, quoted names, numbers and punctuation, '#' comments.
// One vector of tokens per non-blank line; bad characters are reported.

#include <string>
#include <vector>

#include "support/diagnostics.h"
#include "support/source_manager.h"

namespace bondc::dexterity::detail {

struct Token {
  enum class Kind { kIdentifier, kNumber, kPunct };
  Kind kind = Kind::kPunct;
  std::string text;     // identifier (unquoted), number as written, or the punctuation
  double number = 0.0;  // the value of a kNumber
  SourceRange range;
  [[nodiscard]] bool is(const char* punct) const { return kind == Kind::kPunct && text == punct; }
};

// Lexes `file`. Reports [invalid-character] and [unterminated-string] and
// leaves the offending characters out.
std::vector<std::vector<Token>> lex_lines(const SourceManager& sources, FileId file,
                                          DiagnosticEngine& diags);

// The range just past the last token of a line (where a missing token would go).
SourceRange end_of(const std::vector<Token>& line);

// The names of `items` for closest_spelling().
template <class Range, class Get>
std::vector<std::string> names_of(const Range& items, Get get) {
  std::vector<std::string> out;
  for (const auto& item : items) out.push_back(get(item));
  return out;
}

}  // namespace bondc::dexterity::detail
