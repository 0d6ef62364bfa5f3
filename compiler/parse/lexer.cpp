#include "parse/lexer.h"

#include <string>

namespace bondc {
namespace {

bool is_ident_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_ident_start(c) || is_digit(c); }

}  // namespace

const char* token_kind_name(TokenKind kind) {
  switch (kind) {
    case TokenKind::kEnd: return "end of file";
    case TokenKind::kIdentifier: return "identifier";
    case TokenKind::kNumber: return "number";
    case TokenKind::kString: return "string";
    case TokenKind::kLBrace: return "'{'";
    case TokenKind::kRBrace: return "'}'";
    case TokenKind::kLParen: return "'('";
    case TokenKind::kRParen: return "')'";
    case TokenKind::kLBracket: return "'['";
    case TokenKind::kRBracket: return "']'";
    case TokenKind::kSemicolon: return "';'";
    case TokenKind::kColon: return "':'";
    case TokenKind::kComma: return "','";
    case TokenKind::kDot: return "'.'";
    case TokenKind::kArrow: return "'->'";
    case TokenKind::kPlus: return "'+'";
    case TokenKind::kMinus: return "'-'";
    case TokenKind::kStar: return "'*'";
    case TokenKind::kSlash: return "'/'";
    case TokenKind::kCaret: return "'^'";
    case TokenKind::kEqual: return "'='";
    case TokenKind::kInvalid: return "invalid character";
  }
  return "token";
}

Lexer::Lexer(const SourceManager& sources, FileId file, DiagnosticEngine& diags)
    : text_(sources.text(file)), file_(file), diags_(diags) {}

Token Lexer::make(TokenKind kind, std::uint32_t begin, std::uint32_t end) const {
  Token t;
  t.kind = kind;
  t.text = text_.substr(begin, end - begin);
  t.range = SourceRange{SourceLocation{file_, begin}, end};
  return t;
}

void Lexer::skip_trivia() {
  const auto n = static_cast<std::uint32_t>(text_.size());
  while (pos_ < n) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '/') {
      while (pos_ < n && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && pos_ + 1 < n && text_[pos_ + 1] == '*') {
      std::uint32_t begin = pos_;
      pos_ += 2;
      while (pos_ + 1 < n && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) ++pos_;
      if (pos_ + 1 >= n) {
        pos_ = n;
        diags_.error("unterminated-comment", make(TokenKind::kInvalid, begin, begin + 2).range,
                     "unterminated /* comment");
        return;
      }
      pos_ += 2;
    } else {
      return;
    }
  }
}

Token Lexer::lex_number(std::uint32_t begin) {
  const auto n = static_cast<std::uint32_t>(text_.size());
  while (pos_ < n && is_digit(text_[pos_])) ++pos_;
  if (pos_ < n && text_[pos_] == '.' && pos_ + 1 < n && is_digit(text_[pos_ + 1])) {
    ++pos_;
    while (pos_ < n && is_digit(text_[pos_])) ++pos_;
  } else if (pos_ < n && text_[pos_] == '.' && !(pos_ + 1 < n && is_ident_start(text_[pos_ + 1]))) {
    ++pos_;  // "1." is a number; "x.p1" style member access never follows a digit
  }
  if (pos_ < n && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
    std::uint32_t save = pos_;
    ++pos_;
    if (pos_ < n && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
    if (pos_ < n && is_digit(text_[pos_])) {
      while (pos_ < n && is_digit(text_[pos_])) ++pos_;
    } else {
      pos_ = save;  // "2e" is the number 2 followed by the identifier e
    }
  }
  return make(TokenKind::kNumber, begin, pos_);
}

Token Lexer::next() {
  skip_trivia();
  const auto n = static_cast<std::uint32_t>(text_.size());
  if (pos_ >= n) return make(TokenKind::kEnd, n, n);
  std::uint32_t begin = pos_;
  char c = text_[pos_];
  if (is_ident_start(c)) {
    while (pos_ < n && is_ident_char(text_[pos_])) ++pos_;
    return make(TokenKind::kIdentifier, begin, pos_);
  }
  if (is_digit(c)) return lex_number(begin);
  ++pos_;
  switch (c) {
    case '{': return make(TokenKind::kLBrace, begin, pos_);
    case '}': return make(TokenKind::kRBrace, begin, pos_);
    case '(': return make(TokenKind::kLParen, begin, pos_);
    case ')': return make(TokenKind::kRParen, begin, pos_);
    case '[': return make(TokenKind::kLBracket, begin, pos_);
    case ']': return make(TokenKind::kRBracket, begin, pos_);
    case ';': return make(TokenKind::kSemicolon, begin, pos_);
    case ':': return make(TokenKind::kColon, begin, pos_);
    case ',': return make(TokenKind::kComma, begin, pos_);
    case '.': return make(TokenKind::kDot, begin, pos_);
    case '+': return make(TokenKind::kPlus, begin, pos_);
    case '*': return make(TokenKind::kStar, begin, pos_);
    case '/': return make(TokenKind::kSlash, begin, pos_);
    case '^': return make(TokenKind::kCaret, begin, pos_);
    case '=': return make(TokenKind::kEqual, begin, pos_);
    case '-':
      if (pos_ < n && text_[pos_] == '>') {
        ++pos_;
        return make(TokenKind::kArrow, begin, pos_);
      }
      return make(TokenKind::kMinus, begin, pos_);
    case '"': {
      while (pos_ < n && text_[pos_] != '"' && text_[pos_] != '\n') ++pos_;
      if (pos_ >= n || text_[pos_] != '"') {
        diags_.error("unterminated-string", make(TokenKind::kInvalid, begin, begin + 1).range,
                     "missing terminating '\"' character");
        // Recover as a string up to the end of the line.
        Token t = make(TokenKind::kString, begin, pos_);
        t.text = text_.substr(begin + 1, pos_ - begin - 1);
        t.malformed = true;
        return t;
      }
      ++pos_;
      Token t = make(TokenKind::kString, begin, pos_);
      t.text = text_.substr(begin + 1, pos_ - begin - 2);
      return t;
    }
    default: break;
  }
  // A run of bytes that start no token is reported once.
  while (pos_ < n) {
    char d = text_[pos_];
    if (is_ident_char(d) || d == ' ' || d == '\n' || d == '\t' || d == '\r' ||
        std::string_view("{}()[];:,.+-*/^=\"").find(d) != std::string_view::npos)
      break;
    ++pos_;
  }
  Token bad = make(TokenKind::kInvalid, begin, pos_);
  auto u = static_cast<unsigned char>(c);
  char hex[8];
  static const char kDigits[] = "0123456789abcdef";
  hex[0] = '0'; hex[1] = 'x'; hex[2] = kDigits[u >> 4]; hex[3] = kDigits[u & 15]; hex[4] = 0;
  std::string what = (u >= 0x20 && u < 0x7f) ? std::string("'") + c + "'" : std::string("byte ") + hex;
  diags_.error("invalid-character", bad.range, "invalid character " + what + " in source");
  return bad;
}

}  // namespace bondc
