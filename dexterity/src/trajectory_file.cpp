#include "bondc/dexterity/trajectory_file.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace bondc::dexterity {

namespace {

struct Cell {
  std::string_view text;
  SourceRange range;
};

// The comma-separated cells of one line, trimmed of blanks.
std::vector<Cell> split(std::string_view line, FileId file, std::size_t offset) {
  std::vector<Cell> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', begin), line.size());
    std::size_t b = begin, e = end;
    while (b < e && (line[b] == ' ' || line[b] == '\t')) ++b;
    while (e > b && (line[e - 1] == ' ' || line[e - 1] == '\t' || line[e - 1] == '\r')) --e;
    cells.push_back({line.substr(b, e - b),
                     SourceRange{SourceLocation{file, static_cast<std::uint32_t>(offset + b)},
                                 static_cast<std::uint32_t>(offset + std::max(e, b + 1))}});
    if (end == line.size()) return cells;
    begin = end + 1;
  }
}

std::optional<double> parse_number(std::string_view text) {
  const std::string s(text);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::optional<std::vector<TrajectorySample>> parse_trajectory(const robot::RobotModel& model,
                                                              const SourceManager& sources, FileId file,
                                                              DiagnosticEngine& diags) {
  const std::size_t errors_before = diags.error_count();
  const std::string_view text = sources.text(file);
  const auto columns = static_cast<std::size_t>(model.dof()) + 1;
  std::string expected = "time";
  for (const robot::Joint& j : model.joints()) expected += ", " + j.name;
  std::vector<TrajectorySample> samples;
  std::size_t offset = 0;
  bool first = true;
  while (offset < text.size()) {
    const std::size_t end = std::min(text.find('\n', offset), text.size());
    const std::string_view line = text.substr(offset, end - offset);
    const std::size_t line_start = offset;
    offset = end + 1;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::vector<Cell> cells = split(line, file, line_start);
    const bool header = first && !parse_number(cells.front().text);
    first = false;
    if (cells.size() != columns) {
      diags.error("column-count", cells.back().range,
                  "expected " + std::to_string(columns) + " columns (" + expected + "), found " +
                      std::to_string(cells.size()));
      continue;
    }
    if (header) continue;
    TrajectorySample s{0.0, Eigen::VectorXd(model.dof())};
    bool ok = true;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::optional<double> v = parse_number(cells[c].text);
      if (!v) {
        diags.error("bad-number", cells[c].range, "'" + std::string(cells[c].text) + "' is not a number");
        ok = false;
        continue;
      }
      if (c == 0) {
        s.time = *v;
      } else {
        s.q[static_cast<Eigen::Index>(c - 1)] = *v;
      }
    }
    if (!ok) continue;
    if (!samples.empty() && !(s.time > samples.back().time)) {
      diags.error("time-order", cells.front().range,
                  "time " + std::string(cells.front().text) + " s does not follow the previous sample's");
      continue;
    }
    samples.push_back(std::move(s));
  }
  if (diags.error_count() > errors_before) return std::nullopt;
  if (samples.empty()) {
    diags.error("column-count", SourceRange{SourceLocation{file, 0}, 0},
                "the trajectory has no samples (rows: " + expected + ")");
    return std::nullopt;
  }
  return samples;
}

}  // namespace bondc::dexterity
