#include "line_lexer.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace bondc::dexterity::detail {

namespace {

bool identifier_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identifier_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool number_char(char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; }

}  // namespace

std::vector<std::vector<Token>> lex_lines(const SourceManager& sources, FileId file,
                                          DiagnosticEngine& diags) {
  const std::string_view text = sources.text(file);
  std::vector<std::vector<Token>> lines(1);
  const auto range = [file](std::size_t begin, std::size_t end) {
    return SourceRange{SourceLocation{file, static_cast<std::uint32_t>(begin)},
                       static_cast<std::uint32_t>(end)};
  };
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const std::size_t start = i;
    if (c == '\n') {
      if (!lines.back().empty()) lines.emplace_back();
      ++i;
    } else if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (identifier_start(c)) {
      while (i < text.size() && identifier_char(text[i])) ++i;
      lines.back().push_back({Token::Kind::kIdentifier, std::string(text.substr(start, i - start)), 0.0,
                              range(start, i)});
    } else if (c == '"') {
      ++i;
      while (i < text.size() && text[i] != '"' && text[i] != '\n') ++i;
      if (i >= text.size() || text[i] != '"') {
        diags.error("unterminated-string", range(start, i), "missing closing '\"'");
        continue;
      }
      ++i;
      lines.back().push_back({Token::Kind::kIdentifier, std::string(text.substr(start + 1, i - start - 2)),
                              0.0, range(start, i)});
    } else if (number_char(c)) {
      while (i < text.size() && number_char(text[i])) ++i;
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) {
          i = j;
          while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
        }
      }
      const std::string spelling(text.substr(start, i - start));
      char* end = nullptr;
      const double value = std::strtod(spelling.c_str(), &end);
      if (end != spelling.c_str() + spelling.size()) {
        diags.error("syntax-error", range(start, i), "'" + spelling + "' is not a number");
        continue;
      }
      lines.back().push_back({Token::Kind::kNumber, spelling, value, range(start, i)});
    } else if (std::string_view(":[]()+-*/=,").find(c) != std::string_view::npos) {
      ++i;
      lines.back().push_back({Token::Kind::kPunct, std::string(1, c), 0.0, range(start, i)});
    } else {
      ++i;
      diags.error("invalid-character", range(start, i),
                  std::string("unexpected character '") + c + "'");
    }
  }
  if (lines.back().empty()) lines.pop_back();
  return lines;
}

SourceRange end_of(const std::vector<Token>& line) {
  const SourceRange last = line.back().range;
  return SourceRange{SourceLocation{last.begin.file, last.end}, last.end + 1};
}

}  // namespace bondc::dexterity::detail
