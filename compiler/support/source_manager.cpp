#include "support/source_manager.h"

#include <algorithm>
#include <utility>

#include "support/read_file.h"

namespace bondc {

SourceRange SourceRange::join(SourceRange a, SourceRange b) {
  if (!a.valid()) return b;
  if (!b.valid() || a.begin.file != b.begin.file) return a;
  SourceRange r;
  r.begin = a.begin.offset <= b.begin.offset ? a.begin : b.begin;
  r.end = std::max(a.end, b.end);
  return r;
}

std::optional<FileId> SourceManager::load(const std::string& path, std::string& error) {
  FileText read = read_regular_file(path, max_file_size_);
  if (!read.text) {
    error = std::move(read.error);
    return std::nullopt;
  }
  return add(path, std::move(*read.text));
}

FileId SourceManager::add(std::string path, std::string text) {
  File f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.line_starts.push_back(0);
  for (std::uint32_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n') f.line_starts.push_back(i + 1);
  files_.push_back(std::move(f));
  return static_cast<FileId>(files_.size() - 1);
}

LineColumn SourceManager::line_column(SourceLocation loc) const {
  if (!loc.valid() || loc.file >= files_.size()) return {};
  const auto& starts = files_[loc.file].line_starts;
  auto it = std::upper_bound(starts.begin(), starts.end(), loc.offset);
  auto line = static_cast<std::uint32_t>(it - starts.begin());
  return {line, loc.offset - starts[line - 1] + 1};
}

std::string_view SourceManager::line_text(FileId f, std::uint32_t line) const {
  const File& file = files_[f];
  if (line == 0 || line > file.line_starts.size()) return {};
  std::uint32_t begin = file.line_starts[line - 1];
  std::uint32_t end = line < file.line_starts.size()
                          ? file.line_starts[line] - 1
                          : static_cast<std::uint32_t>(file.text.size());
  std::string_view v(file.text);
  v = v.substr(begin, end - begin);
  if (!v.empty() && v.back() == '\r') v.remove_suffix(1);
  return v;
}

}  // namespace bondc
