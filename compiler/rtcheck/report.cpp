#include "rtcheck/report.h"

#include <algorithm>
#include <tuple>

namespace bondc::rtcheck {

void Report::add(const CallGraph& graph) {
  for (Finding& f : analyse(graph))
    if (finding_sites_.insert({f.where, f.category}).second) findings_.push_back(std::move(f));
  for (const Unverified& u : graph.unverified)
    if (unverified_keys_.insert(u.key).second) unverified_.push_back(u);
}

void Report::merge(Report&& other) {
  for (Finding& f : other.findings_)
    if (finding_sites_.insert({f.where, f.category}).second) findings_.push_back(std::move(f));
  for (Unverified& u : other.unverified_)
    if (unverified_keys_.insert(u.key).second) unverified_.push_back(std::move(u));
  suppressions_.merge(other.suppressions_);
  malformed_.merge(other.malformed_);
}

void Report::add_suppression(const Location& where, const SuppressionComment& comment) {
  if (comment.suppression)
    suppressions_.emplace(std::make_pair(where.file, where.line), *comment.suppression);
  else
    malformed_.emplace(where, comment.error);
}

namespace {

// "step -> f (12:5) -> std::vector<double>::push_back (/usr/include/...:9:3)":
// a location names its file only when it differs from the one before.
void print_chain(std::ostream& out, const std::vector<ChainLink>& chain) {
  const Location& entry = chain.front().where;
  out << to_string(entry) << ": note: call chain: " << chain.front().name;
  const std::string* file = &entry.file;
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const Location& at = chain[i].where;
    out << " -> " << chain[i].name << " (";
    if (at.file != *file) out << at.file << ":";
    out << at.line << ":" << at.column << ")";
    file = &at.file;
  }
  out << "\n";
}

}  // namespace

bool Report::suppressed(const Finding& f) const {
  for (unsigned line : {f.where.line, f.where.line - 1}) {
    auto it = suppressions_.find({f.where.file, line});
    if (it == suppressions_.end()) continue;
    const std::vector<Category>& allowed = it->second.categories;
    if (std::find(allowed.begin(), allowed.end(), f.category) != allowed.end()) return true;
  }
  return false;
}

Summary Report::print(std::ostream& out, int entries, int functions) const {
  std::vector<const Finding*> shown;
  Summary s;
  for (const Finding& f : findings_) {
    if (suppressed(f))
      ++s.suppressed;
    else
      shown.push_back(&f);
  }
  std::sort(shown.begin(), shown.end(), [](const Finding* a, const Finding* b) {
    return std::tie(a->where, a->category) < std::tie(b->where, b->category);
  });
  for (const auto& [where, message] : malformed_) {
    out << to_string(where) << ": error: " << message << " [rt-suppression]\n";
    ++s.errors;
  }
  for (const Finding* f : shown) {
    const bool warning = is_warning(f->category);
    out << to_string(f->where) << (warning ? ": warning: " : ": error: ") << f->message << " [rt-"
        << name(f->category) << "]\n";
    print_chain(out, f->chain);
    ++(warning ? s.warnings : s.errors);
  }
  std::vector<const Unverified*> unverified;
  for (const Unverified& u : unverified_) unverified.push_back(&u);
  std::sort(unverified.begin(), unverified.end(),
            [](const Unverified* a, const Unverified* b) { return std::tie(a->where, a->key) < std::tie(b->where, b->key); });
  for (const Unverified* u : unverified) out << to_string(u->where) << ": note: unverified: " << u->what << "\n";
  s.unverified = static_cast<int>(unverified.size());
  out << "rtcheck: " << entries << (entries == 1 ? " entry point, " : " entry points, ") << functions
      << (functions == 1 ? " function checked: " : " functions checked: ") << s.errors << (s.errors == 1 ? " error, " : " errors, ") << s.warnings
      << (s.warnings == 1 ? " warning, " : " warnings, ") << s.unverified << " unverified, " << s.suppressed
      << " suppressed\n";
  return s;
}

}  // namespace bondc::rtcheck
