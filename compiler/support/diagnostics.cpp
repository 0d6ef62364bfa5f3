#include "support/diagnostics.h"

#include <algorithm>

namespace bondc {
namespace {

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
    case Severity::Fatal: return "fatal error";
  }
  return "error";
}

// Source lines longer than this are shown as a window around the caret, so
// that a 10 MB line does not flood the terminal.
constexpr std::uint32_t kSnippetWidth = 100;

char printable(char c) {
  auto u = static_cast<unsigned char>(c);
  if (c == '\t') return ' ';
  return (u < 0x20 || u >= 0x7f) ? '?' : c;
}

}  // namespace

DiagnosticEngine::Builder& DiagnosticEngine::Builder::note(SourceRange range, std::string message) {
  if (diag_) diag_->notes.push_back({range, std::move(message)});
  return *this;
}

DiagnosticEngine::Builder DiagnosticEngine::report(Severity severity, std::string code,
                                                   SourceRange range, std::string message) {
  if (limit_reached_) return Builder(nullptr);
  // A submodel instantiated twice is checked twice; say each thing once.
  std::string key = std::to_string(range.begin.file) + ':' + std::to_string(range.begin.offset) + ':' +
                    std::to_string(range.end) + ':' + code + ':' + message;
  if (!seen_.insert(std::move(key)).second) return Builder(nullptr);
  if (severity == Severity::Error || severity == Severity::Fatal) {
    if (error_limit_ != 0 && errors_ >= error_limit_) {
      limit_reached_ = true;
      diags_.push_back({Severity::Fatal, "error-limit", {},
                        "too many errors emitted, stopping now", {}});
      return Builder(nullptr);
    }
    ++errors_;
  } else if (severity == Severity::Warning) {
    ++warnings_;
  }
  diags_.push_back({severity, std::move(code), range, std::move(message), {}});
  return Builder(&diags_.back());
}

void DiagnosticEngine::print_location_line(std::ostream& out, Severity severity,
                                           SourceRange range, const std::string& message,
                                           const std::string& code) const {
  if (range.valid()) {
    LineColumn lc = sources_.line_column(range.begin);
    out << sources_.path(range.begin.file) << ':' << lc.line << ':' << lc.column << ": ";
  } else if (severity != Severity::Note) {
    out << "bondc: ";
  }
  out << severity_name(severity) << ": " << message;
  if (!code.empty()) out << " [" << code << ']';
  out << '\n';
}

void DiagnosticEngine::print_snippet(std::ostream& out, SourceRange range) const {
  if (!range.valid()) return;
  LineColumn lc = sources_.line_column(range.begin);
  std::string_view line = sources_.line_text(range.begin.file, lc.line);
  std::uint32_t col = lc.column - 1;  // 0-based byte column of the caret
  std::uint32_t len = range.end > range.begin.offset ? range.end - range.begin.offset : 1;
  // Clip the underline to the first line of the range.
  len = std::min<std::uint32_t>(len, static_cast<std::uint32_t>(line.size()) > col
                                         ? static_cast<std::uint32_t>(line.size()) - col
                                         : 1);
  std::uint32_t first = 0;
  std::string prefix, suffix;
  if (line.size() > kSnippetWidth) {
    first = col > kSnippetWidth / 2 ? col - kSnippetWidth / 2 : 0;
    if (first > 0) prefix = "...";
    if (first + kSnippetWidth < line.size()) suffix = "...";
    line = line.substr(first, kSnippetWidth);
    len = std::min(len, kSnippetWidth - (col - first));
  }
  std::string shown = prefix;
  for (char c : line) shown.push_back(printable(c));
  shown += suffix;
  out << shown << '\n';
  std::string caret(prefix.size() + (col - first), ' ');
  caret.push_back('^');
  if (len > 1) caret.append(len - 1, '~');
  out << caret << '\n';
}

void DiagnosticEngine::print(std::ostream& out, const Diagnostic& d) const {
  print_location_line(out, d.severity, d.range, d.message, d.code);
  print_snippet(out, d.range);
  for (const Note& n : d.notes) {
    print_location_line(out, Severity::Note, n.range, n.message, "");
    print_snippet(out, n.range);
  }
}

void DiagnosticEngine::print(std::ostream& out) const {
  for (const Diagnostic& d : diags_) print(out, d);
  if (errors_ == 0 && warnings_ == 0) return;
  if (warnings_) out << warnings_ << (warnings_ == 1 ? " warning" : " warnings");
  if (warnings_ && errors_) out << " and ";
  if (errors_) out << errors_ << (errors_ == 1 ? " error" : " errors");
  out << " generated.\n";
}

}  // namespace bondc
