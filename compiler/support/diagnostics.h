#pragma once
/// @file
/// Diagnostics in the form clang prints them:
///
///     model.bg:12:5: error: undefined name 'sprng' [undefined-name]
///         bond sprng -> j1;
///              ^~~~~
///     model.bg:4:3: note: did you mean 'spring'?
///
/// Every diagnostic has a severity, a stable code (the bracketed name, one
/// per kind of problem, listed in docs/diagnostics.md), a primary range and
/// any number of notes. The engine collects them in emission order and stops
/// accepting errors after a limit, as clang's -ferror-limit does.

#include <cstddef>
#include <ostream>
#include <string>
#include <unordered_set>
#include <vector>

#include "support/source_manager.h"

namespace bondc {

enum class Severity { Note, Warning, Error, Fatal };

struct Note {
  SourceRange range;  ///< may be invalid: a note without a location
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;
  SourceRange range;
  std::string message;
  std::vector<Note> notes;
};

class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(const SourceManager& sources, std::size_t error_limit = 20)
      : sources_(sources), error_limit_(error_limit) {}

  /// The files the diagnostics point into (elaboration resolves paths written
  /// in a file, such as a robot's URDF, against that file's directory).
  const SourceManager& sources() const { return sources_; }

  /// Builder returned by report(): attach notes with note().
  class Builder {
   public:
    Builder& note(SourceRange range, std::string message);
    Builder& note(std::string message) { return note(SourceRange{}, std::move(message)); }

   private:
    friend class DiagnosticEngine;
    explicit Builder(Diagnostic* d) : diag_(d) {}
    Diagnostic* diag_;  // null when the diagnostic was dropped past the limit
  };

  Builder error(std::string code, SourceRange range, std::string message) {
    return report(Severity::Error, std::move(code), range, std::move(message));
  }
  Builder warning(std::string code, SourceRange range, std::string message) {
    return report(Severity::Warning, std::move(code), range, std::move(message));
  }
  Builder report(Severity severity, std::string code, SourceRange range, std::string message);

  std::size_t error_count() const { return errors_; }
  std::size_t warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }
  /// True once the error limit was reached: callers should stop early.
  bool limit_reached() const { return limit_reached_; }
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }

  /// Prints every diagnostic clang-style, then a summary line if any.
  void print(std::ostream& out) const;
  /// Prints one diagnostic (with its notes).
  void print(std::ostream& out, const Diagnostic& d) const;

 private:
  void print_location_line(std::ostream& out, Severity severity, SourceRange range,
                           const std::string& message, const std::string& code) const;
  void print_snippet(std::ostream& out, SourceRange range) const;

  const SourceManager& sources_;
  std::size_t error_limit_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
  bool limit_reached_ = false;
  std::vector<Diagnostic> diags_;
  std::unordered_set<std::string> seen_;  // location, code and message of each one reported
};

}  // namespace bondc
