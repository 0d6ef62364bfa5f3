#include "parse/lexer.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace bondc {
namespace {

std::vector<Token> lex(const std::string& text, std::size_t* errors = nullptr) {
  static SourceManager sm;  // tokens view into its buffers
  FileId f = sm.add("lex.bg", text);
  DiagnosticEngine d(sm, 0);
  Lexer lexer(sm, f, d);
  std::vector<Token> out;
  for (Token t = lexer.next(); !t.is(TokenKind::kEnd); t = lexer.next()) out.push_back(t);
  if (errors) *errors = d.error_count();
  return out;
}

TEST(Lexer, TokensWithRanges) {
  auto t = lex("bond a -> j1; // comment\n  x^2");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_TRUE(t[0].is_identifier("bond"));
  EXPECT_EQ(t[2].kind, TokenKind::kArrow);
  EXPECT_EQ(t[3].text, "j1");
  EXPECT_EQ(t[4].kind, TokenKind::kSemicolon);
  EXPECT_EQ(t[5].range.begin.offset, 27u);
  EXPECT_EQ(t[6].kind, TokenKind::kCaret);
}

TEST(Lexer, Numbers) {
  auto t = lex("1 2.5 1e-3 4.2E+7 2e");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[2].text, "1e-3");
  EXPECT_EQ(t[3].text, "4.2E+7");
  EXPECT_EQ(t[4].text, "2");  // "2e" is 2 followed by the name e
  EXPECT_TRUE(t[5].is_identifier("e"));
}

TEST(Lexer, MemberAccessAfterNameIsNotANumber) {
  auto t = lex("tf.p1 x.q");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[1].kind, TokenKind::kDot);
  EXPECT_TRUE(t[2].is_identifier("p1"));
}

TEST(Lexer, BlockCommentsAndStrings) {
  auto t = lex("/* a\n b */ import \"lib/x.bg\";");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1].kind, TokenKind::kString);
  EXPECT_EQ(t[1].text, "lib/x.bg");
}

TEST(Lexer, ReportsBadInputOnceAndGoesOn) {
  std::size_t errors = 0;
  auto t = lex("a \x01\x02\x03 b @ c", &errors);
  EXPECT_EQ(errors, 2u);
  std::size_t names = 0;
  for (const Token& tok : t) names += tok.is(TokenKind::kIdentifier);
  EXPECT_EQ(names, 3u);
}

TEST(Lexer, UnterminatedCommentAndString) {
  std::size_t errors = 0;
  lex("a /* never closed", &errors);
  EXPECT_EQ(errors, 1u);
  lex("import \"no end\n", &errors);
  EXPECT_EQ(errors, 1u);
}

}  // namespace
}  // namespace bondc
