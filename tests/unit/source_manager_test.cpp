#include "support/diagnostics.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace bondc {
namespace {

TEST(SourceManager, LineAndColumnAreOneBased) {
  SourceManager sm;
  FileId f = sm.add("a.bg", "ab\ncd\n\nxyz");
  EXPECT_EQ(sm.line_column({f, 0}).line, 1u);
  EXPECT_EQ(sm.line_column({f, 4}).line, 2u);
  EXPECT_EQ(sm.line_column({f, 4}).column, 2u);
  EXPECT_EQ(sm.line_column({f, 9}).line, 4u);
  EXPECT_EQ(sm.line_text(f, 2), "cd");
  EXPECT_EQ(sm.line_text(f, 3), "");
  EXPECT_EQ(sm.line_text(f, 4), "xyz");
}

TEST(SourceManager, RefusesNonRegularFiles) {
  SourceManager sm;
  std::string error;
  EXPECT_FALSE(sm.load("/dev/zero", error).has_value());
  EXPECT_EQ(error, "not a regular file (a device, a FIFO or a socket)");
  EXPECT_FALSE(sm.load("/nonexistent/file.bg", error).has_value());
}

TEST(Diagnostics, PrintsClangStyleWithCaretAndNotes) {
  SourceManager sm;
  FileId f = sm.add("m.bg", "model M {\n  bond a -> sprng;\n}\n");
  DiagnosticEngine d(sm);
  d.error("undefined-name", {{f, 22}, 27}, "use of undeclared element 'sprng'").note({{f, 0}, 5}, "here");
  std::ostringstream out;
  d.print(out);
  EXPECT_EQ(out.str(),
            "m.bg:2:13: error: use of undeclared element 'sprng' [undefined-name]\n"
            "  bond a -> sprng;\n"
            "            ^~~~~\n"
            "m.bg:1:1: note: here\n"
            "model M {\n"
            "^~~~~\n"
            "1 error generated.\n");
}

TEST(Diagnostics, LongLinesAreShownAsAWindow) {
  SourceManager sm;
  std::string line(100000, 'x');
  line[50000] = '?';
  FileId f = sm.add("long.bg", line);
  DiagnosticEngine d(sm);
  d.error("invalid-character", {{f, 50000}, 50001}, "bad");
  std::ostringstream out;
  d.print(out);
  EXPECT_LT(out.str().size(), 400u);
  EXPECT_NE(out.str().find("long.bg:1:50001: error: bad"), std::string::npos);
  // The caret still points at the offending byte inside the window.
  std::string text = out.str();
  auto first_nl = text.find('\n');
  auto second_nl = text.find('\n', first_nl + 1);
  std::string shown = text.substr(first_nl + 1, second_nl - first_nl - 1);
  std::string caret = text.substr(second_nl + 1, text.find('\n', second_nl + 1) - second_nl - 1);
  ASSERT_LT(caret.find('^'), shown.size());
  EXPECT_EQ(shown[caret.find('^')], '?');
}

TEST(Diagnostics, StopsAtTheErrorLimit) {
  SourceManager sm;
  FileId f = sm.add("x.bg", "abcdefghijklmnopqrstuvwxyz");
  DiagnosticEngine d(sm, 3);
  for (std::uint32_t i = 0; i < 10; ++i) d.error("e", {{f, i}, i + 1}, "error " + std::to_string(i));
  EXPECT_TRUE(d.limit_reached());
  ASSERT_EQ(d.diagnostics().size(), 4u);
  EXPECT_EQ(d.diagnostics().back().code, "error-limit");
}

TEST(Diagnostics, IdenticalDiagnosticsAreReportedOnce) {
  SourceManager sm;
  FileId f = sm.add("x.bg", "abc");
  DiagnosticEngine d(sm);
  d.warning("w", {{f, 0}, 1}, "same");
  d.warning("w", {{f, 0}, 1}, "same");
  EXPECT_EQ(d.diagnostics().size(), 1u);
  EXPECT_EQ(d.warning_count(), 1u);
}

}  // namespace
}  // namespace bondc
