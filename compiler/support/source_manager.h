#pragma once
/// @file
/// Source files held in memory and the locations and ranges that point into
/// them. Every AST and IR node carries a SourceRange so that diagnostics can
/// quote the user's text (clang-style).

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bondc {

/// Index of a file in the SourceManager; kNoFile marks a missing location.
using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0xFFFFFFFFu;

/// A byte offset into one file.
struct SourceLocation {
  FileId file = kNoFile;
  std::uint32_t offset = 0;
  bool valid() const { return file != kNoFile; }
};

/// The half-open byte range [begin, end) of one file.
struct SourceRange {
  SourceLocation begin;
  std::uint32_t end = 0;  ///< offset one past the last byte, same file as begin
  bool valid() const { return begin.valid(); }
  static SourceRange join(SourceRange a, SourceRange b);
};

/// A 1-based line and column (columns count bytes, as clang does).
struct LineColumn {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

/// Owns the text of every file read during one compilation.
class SourceManager {
 public:
  /// Larger files are refused: offsets are 32-bit and no model is that big.
  static constexpr std::uintmax_t kDefaultMaxFileSize = std::uintmax_t{256} << 20;
  /// Lowers the size limit (the fuzzer does, so that an import of a large
  /// system file cannot stall it).
  void set_max_file_size(std::uintmax_t bytes) { max_file_size_ = bytes; }

  /// Reads `path` from disk (a regular file of at most the size limit, see
  /// read_regular_file()). On failure returns nullopt and sets `error` to the
  /// reason.
  std::optional<FileId> load(const std::string& path, std::string& error);
  /// Adds an in-memory buffer (tests, fuzzing) under the display name `path`.
  FileId add(std::string path, std::string text);

  const std::string& path(FileId f) const { return files_[f].path; }
  std::string_view text(FileId f) const { return files_[f].text; }
  LineColumn line_column(SourceLocation loc) const;
  /// The text of the 1-based `line`, without its line terminator.
  std::string_view line_text(FileId f, std::uint32_t line) const;
  std::size_t file_count() const { return files_.size(); }

 private:
  struct File {
    std::string path;
    std::string text;
    std::vector<std::uint32_t> line_starts;  // offsets of the first byte of each line
  };
  // A deque, so that adding a file never moves another one's text: tokens
  // and AST names are views into it.
  std::deque<File> files_;
  std::uintmax_t max_file_size_ = kDefaultMaxFileSize;
};

}  // namespace bondc
