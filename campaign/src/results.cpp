#include "bondc/campaign/results.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "bondc/campaign/run_metrics.h"
#include "bondc/campaign/run_plan.h"
#include "bondc/experiments/table.h"

namespace bondc::campaign {
namespace fs = std::filesystem;
using experiments::format_number;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Six significant digits: what a reader compares (results.csv keeps all).
std::string shown(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

// The fields of a CSV line, as written (quotes kept).
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

std::string unquote(const std::string& field) {
  if (field.size() < 2 || field.front() != '"') return field;
  std::string s;
  for (std::size_t i = 1; i + 1 < field.size(); ++i) {
    s += field[i];
    if (field[i] == '"') ++i;
  }
  return s;
}

std::vector<std::string> param_columns(const Campaign& c) {
  std::vector<std::string> names;
  for (const Limit& l : c.limits)
    if (!l.scale_by.empty()) names.push_back("param_" + l.scale_by);
  return names;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// The files' own columns, around the dimensions' and the parameters'.
constexpr const char* kLeadingColumns[] = {"run", "status"};
constexpr const char* kTimingColumns[] = {"rank", "wall_s"};
constexpr const char* kReasonColumn = "reason";

std::string header(const Campaign& c, bool timing) {
  std::vector<std::string> h(std::begin(kLeadingColumns), std::end(kLeadingColumns));
  for (const std::string& d : dimension_columns(c)) h.push_back(d);
  for (const MetricSpec& m : kMetrics) h.emplace_back(m.name);
  for (const std::string& p : param_columns(c)) h.push_back(p);
  if (timing) h.insert(h.end(), std::begin(kTimingColumns), std::end(kTimingColumns));
  h.emplace_back(kReasonColumn);
  return join(h) + "\n";
}

std::string row_text(const RunRow& r, bool timing) {
  std::vector<std::string> f{std::to_string(r.index), r.status};
  f.insert(f.end(), r.columns.begin(), r.columns.end());
  for (double m : r.metrics) f.push_back(format_number(m));
  for (double p : r.params) f.push_back(format_number(p));
  if (timing) f.insert(f.end(), {std::to_string(r.rank), format_number(r.wall_seconds)});
  f.push_back(quote(r.reason));
  return join(f) + "\n";
}

double value(const std::string& field) {
  if (field == "nan") return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(field.c_str(), &end);
  return end != field.c_str() ? v : std::nan("");
}

// How far one run's metric is past a limit (> 0: exceeded), the bounds
// scaled by the run's parameter when the limit has one. A metric the run
// did not log, or a parameter its controller does not have, is past any
// limit, except the contact metrics, which are nan when nothing was
// touched.
double excess(const Limit& l, std::size_t param, const RunRow& r) {
  const std::size_t m = *find_metric(l.metric);
  const double v = r.metrics[m];
  if (std::isnan(v)) return kMetrics[m].nan_is_no_contact ? -kInf : kInf;
  const double scale = l.scale_by.empty() ? 1.0 : r.params[param];
  if (std::isnan(scale)) return kInf;
  double past = -kInf;
  if (l.at_most) past = std::max(past, v - *l.at_most * scale);
  if (l.at_least) past = std::max(past, *l.at_least * scale - v);
  return past;
}

// The first column in results.csv of dimension `d` (one of c's).
std::optional<std::size_t> column_of(const Campaign& c, const Dimension* d) {
  std::vector<std::size_t> widths;
  dimension_columns(c, &widths);
  std::size_t column = 0;
  for (std::size_t i = 0; i < c.dimensions.size(); column += widths[i++])
    if (&c.dimensions[i] == d) return column;
  return std::nullopt;
}

std::string limit_text(const Limit& l) {
  std::string t = l.run.empty() ? l.metric : l.metric + " of run " + l.run;
  auto bound = [&](double b) { return shown(b) + (l.scale_by.empty() ? "" : " * " + l.scale_by); };
  if (l.at_most) t += " <= " + bound(*l.at_most);
  if (l.at_least) t += std::string(l.at_most ? " and" : "") + " >= " + bound(*l.at_least);
  return t;
}

}  // namespace

std::string rows_header(const Campaign& c) { return header(c, true); }

std::vector<std::string> own_columns() {
  std::vector<std::string> names(std::begin(kLeadingColumns), std::end(kLeadingColumns));
  for (const MetricSpec& m : kMetrics) names.emplace_back(m.name);
  names.insert(names.end(), std::begin(kTimingColumns), std::end(kTimingColumns));
  names.emplace_back(kReasonColumn);
  return names;
}

RowWriter::RowWriter(const Campaign& c, const fs::path& dir, int rank) {
  std::error_code ec;
  fs::create_directories(dir / "rows", ec);
  path_ = (dir / "rows" / ("rank-" + std::to_string(rank) + ".csv")).string();
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    error_ = path_ + ": error: cannot open (" + std::strerror(errno) + ")";
    return;
  }
  if (::lseek(fd_, 0, SEEK_END) == 0) {
    const std::string h = rows_header(c);
    if (::write(fd_, h.data(), h.size()) != ssize_t(h.size())) error_ = path_ + ": error: cannot write";
  }
}

RowWriter::~RowWriter() {
  if (fd_ >= 0) ::close(fd_);
}

bool RowWriter::append(const RunRow& row) {
  if (fd_ < 0) return false;
  // A line cut off by an earlier kill ends without '\n': start afresh.
  std::string line = row_text(row, true);
  char last = '\n';
  const off_t size = ::lseek(fd_, 0, SEEK_END);
  if (size > 0 && ::pread(fd_, &last, 1, size - 1) == 1 && last != '\n') line.insert(line.begin(), '\n');
  if (::write(fd_, line.data(), line.size()) != ssize_t(line.size())) {
    error_ = path_ + ": error: cannot write (" + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

std::map<std::size_t, RunRow> read_rows(const Campaign& c, const fs::path& dir) {
  std::map<std::size_t, RunRow> rows;
  const std::size_t dims = dimension_columns(c).size(), params = param_columns(c).size();
  const std::size_t fields = 2 + dims + kMetricCount + params + 3;
  std::error_code ec;
  std::vector<fs::path> files;
  for (auto it = fs::directory_iterator(dir / "rows", ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().extension() == ".csv") files.push_back(it->path());
  std::sort(files.begin(), files.end());
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::size_t start = text.find('\n');  // after the header
    while (start != std::string::npos && start + 1 < text.size()) {
      const std::size_t end = text.find('\n', start + 1);
      if (end == std::string::npos) break;  // cut off by a kill
      const std::vector<std::string> f = split(text.substr(start + 1, end - start - 1));
      start = end;
      if (f.size() != fields) continue;
      RunRow r;
      r.index = std::size_t(std::strtoull(f[0].c_str(), nullptr, 10));
      if (r.index >= c.run_count() || rows.count(r.index)) continue;
      r.status = f[1];
      std::size_t k = 2;
      for (std::size_t i = 0; i < dims; ++i) r.columns.push_back(f[k++]);
      for (std::size_t i = 0; i < kMetricCount; ++i) r.metrics.push_back(value(f[k++]));
      for (std::size_t i = 0; i < params; ++i) r.params.push_back(value(f[k++]));
      r.rank = std::atoi(f[k++].c_str());
      r.wall_seconds = value(f[k++]);
      r.reason = unquote(f[k]);
      rows.emplace(r.index, std::move(r));
    }
  }
  return rows;
}

int write_results(const Campaign& c, const fs::path& dir, const std::map<std::size_t, RunRow>& rows, int ranks,
                  const std::string& rerun, std::string& report, std::string& error) {
  std::ofstream results(dir / "results.csv", std::ios::binary), timing(dir / "timing.csv", std::ios::binary);
  results << header(c, false);
  timing << "run,rank,wall_s\n";
  std::size_t failed = 0;
  double wall = 0.0;
  for (const auto& [index, r] : rows) {
    results << row_text(r, false);
    timing << index << ',' << r.rank << ',' << format_number(r.wall_seconds) << '\n';
    failed += r.status != "ok";
    wall += r.wall_seconds;
  }
  results.close();
  timing.close();
  if (!results || !timing) {
    error = (dir / "results.csv").string() + ": error: cannot write results.csv or timing.csv";
    return 1;
  }

  std::ostringstream md, out;
  md << "# Campaign " << c.name << "\n\n";
  if (!c.description.empty()) md << c.description << "\n\n";
  md << "Scenario `" << c.scenario.string() << "`; " << rows.size() << " runs (" << failed << " failed) on " << ranks
     << (ranks == 1 ? " rank" : " ranks") << ", " << shown(std::round(wall * 10) / 10)
     << " s of run time in all. Rerun one alone: `" << rerun << " K`.\n\n";
  out << "campaign " << c.name << ": " << rows.size() << " runs, " << failed << " failed\n";

  md << "## Metrics (runs that finished)\n\n| metric | unit | min | max | run of the max |\n| --- | --- | ---: | ---: | ---: |\n";
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    double lo = kInf, hi = -kInf;
    std::size_t at = 0;
    for (const auto& [index, r] : rows) {
      const double v = r.metrics[m];
      if (r.status != "ok" || !std::isfinite(v)) continue;
      lo = std::min(lo, v);
      if (v > hi) hi = v, at = index;
    }
    if (lo > hi) continue;
    md << "| " << kMetrics[m].name << " | " << kMetrics[m].unit << " | " << shown(lo) << " | "
       << shown(hi) << " | " << at << " |\n";
  }

  bool pass = failed == 0;
  if (!c.limits.empty()) {
    md << "\n## Limits\n\n| limit | verdict | runs exceeding | worst value | worst run |\n| --- | --- | ---: | ---: | ---: |\n";
    std::size_t param = 0;
    const std::optional<std::size_t> run_column = column_of(c, c.run_dimension());
    for (const Limit& l : c.limits) {
      std::vector<std::pair<double, std::size_t>> bad;  // by how far past the bound
      double worst = -kInf;
      std::size_t worst_run = 0;
      bool any = false;  // a run the limit bounds
      std::vector<std::string> run_text;
      if (!l.run.empty()) render_value(toml::value<std::string>(l.run), run_text);
      for (const auto& [index, r] : rows) {
        if (r.status != "ok") continue;
        if (!run_text.empty() && run_column && r.columns.at(*run_column) != run_text.front()) continue;
        const double past = excess(l, param, r);
        if (past > worst || !any) worst = past, worst_run = index;
        any = true;
        if (past > 0.0) bad.emplace_back(past, index);
      }
      std::sort(bad.begin(), bad.end(), [](auto a, auto b) { return a.first > b.first; });
      const RunRow* w = any ? &rows.at(worst_run) : nullptr;
      const std::string worst_value = w ? shown(w->metrics[*find_metric(l.metric)]) : "-";
      md << "| " << limit_text(l) << " | " << (bad.empty() ? "holds" : "EXCEEDED") << " | " << bad.size() << " | "
         << worst_value << " | " << worst_run << " |\n";
      out << "  " << (bad.empty() ? "pass " : "FAIL ") << limit_text(l) << ": worst " << worst_value << " (run "
          << worst_run << ")\n";
      for (std::size_t i = 0; i < bad.size() && i < 5; ++i)
        out << "    run " << bad[i].second << " exceeds it; rerun alone: " << rerun << " " << bad[i].second << "\n";
      pass = pass && bad.empty();
      if (!l.scale_by.empty()) ++param;
    }
  }

  // Per value of each list or grid dimension: the worst of the runs there.
  std::vector<std::size_t> widths;
  dimension_columns(c, &widths);
  struct Worst {
    const char* metric;
    bool largest;
  };
  const Worst per_value[] = {
      {"max_contact_force", true}, {"quasi_static_force", true}, {"max_l_c", true}, {"min_controller_balance", false}};
  std::size_t column = 0;
  for (std::size_t i = 0; i < c.dimensions.size(); ++i) {
    const Dimension& d = c.dimensions[i];
    const std::size_t width = widths[i];
    if (d.kind == Dimension::Kind::kUniform || d.size() > 50) {
      column += width;
      continue;
    }
    md << "\n## Per value of " << d.name << "\n\n| " << d.name << " | runs | failed |";
    for (const Worst& w : per_value) md << " " << (w.largest ? "max " : "min ") << w.metric << " |";
    md << "\n| --- | ---: | ---: |";
    for (std::size_t k = 0; k < std::size(per_value); ++k) md << " ---: |";
    md << "\n";
    std::map<std::string, std::vector<const RunRow*>> groups;
    std::vector<std::string> order;
    for (const auto& [index, r] : rows) {
      std::string key;
      for (std::size_t k = column; k < column + width && k < r.columns.size(); ++k)
        key += (key.empty() ? "" : ", ") + r.columns[k];
      if (!groups.count(key)) order.push_back(key);
      groups[key].push_back(&r);
    }
    for (const std::string& key : order) {
      const auto& g = groups[key];
      const auto fails = std::count_if(g.begin(), g.end(), [](const RunRow* r) { return r->status != "ok"; });
      md << "| " << key << " | " << g.size() << " | " << fails << " |";
      for (const auto& [name, largest] : per_value) {
        const std::size_t m = *find_metric(name);
        double best = std::nan("");
        for (const RunRow* r : g)
          if (r->status == "ok" && std::isfinite(r->metrics[m]))
            best = std::isnan(best) ? r->metrics[m] : largest ? std::max(best, r->metrics[m]) : std::min(best, r->metrics[m]);
        md << " " << (std::isnan(best) ? "-" : shown(best)) << " |";
      }
      md << "\n";
    }
    column += width;
  }

  if (failed > 0) {
    md << "\n## Failed runs\n\n| run | reason |\n| ---: | --- |\n";
    std::size_t shown = 0;
    for (const auto& [index, r] : rows) {
      if (r.status == "ok" || shown++ == 20) continue;
      md << "| " << index << " | " << r.reason << " |\n";
      out << "  run " << index << " failed: " << r.reason << "; rerun alone: " << rerun << " " << index << "\n";
    }
  }
  std::ofstream summary(dir / "summary.md", std::ios::binary);
  summary << md.str();
  if (!summary) {
    error = (dir / "summary.md").string() + ": error: cannot write";
    return 1;
  }
  report = out.str();
  return pass ? 0 : 1;
}

}  // namespace bondc::campaign
