#include "bondc/closedloop/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <system_error>

#include "bondc/closedloop/quantity.h"
#include "support/spelling.h"

namespace bondc::closedloop {
namespace fs = std::filesystem;

TomlReader::TomlReader(FileId file, SourceManager& sources, DiagnosticEngine& diags, std::string kind,
                       const std::vector<FileId>& origins)
    : file_(file), sources_(sources), diags_(diags), kind_(std::move(kind)) {
  files_[sources_.path(file_)] = file_;
  for (FileId f : origins) files_[sources_.path(f)] = f;
}

std::optional<toml::table> TomlReader::parse() {
  try {
    return toml::parse(sources_.text(file_), sources_.path(file_));
  } catch (const toml::parse_error& e) {
    error(code("syntax"), range(e.source()), std::string(e.description()));
    return std::nullopt;
  }
}

void TomlTable::finish() {
  for (const auto& [key, value] : table_)
    if (std::find(known_.begin(), known_.end(), key.str()) == known_.end()) reader_.unknown_key(section_, key, known_);
}

// A position of TOML's in the file it names (the scenario, or a patch's
// origin, e.g. a campaign file).
SourceRange TomlReader::range(const toml::source_region& r) {
  const auto it = r.path ? files_.find(*r.path) : files_.end();
  const FileId file = it == files_.end() ? file_ : it->second;
  const std::vector<std::uint32_t>& starts = line_starts(file);
  auto offset = [&](const toml::source_position& p) -> std::uint32_t {
    if (p.line == 0 || p.line > starts.size()) return 0;
    return starts[p.line - 1] + (p.column > 0 ? p.column - 1 : 0);
  };
  const std::uint32_t b = offset(r.begin);
  const std::uint32_t size = static_cast<std::uint32_t>(sources_.text(file).size());
  const std::uint32_t e = std::clamp(offset(r.end), b, size);
  return SourceRange{SourceLocation{file, std::min(b, size)}, e};
}
// A node of the scenario, or a patched value at the patch's `where`.
SourceRange TomlReader::range(const toml::node& n) {
  const auto it = patched_.find(&n);
  return range(it == patched_.end() ? n.source() : it->second->source());
}

void TomlReader::error(const std::string& code, SourceRange where, const std::string& message,
                       const std::string& note) {
  auto b = diags_.error(code, where, message);
  if (!note.empty()) b.note(note);
}

// Typed reads: each reports a wrong type or value at the value and
// leaves `out` alone then.
bool TomlReader::number(TomlTable& r, const std::string& key, const Unit& u, double& out, bool positive) {
  const toml::node* n = r.get(key);
  if (n == nullptr) return false;
  return number_node(*n, key, u, out, positive);
}
bool TomlReader::number_node(const toml::node& n, const std::string& key, const Unit& u, double& out, bool positive) {
  double v = 0.0;
  if (const auto* s = n.as_string()) {
    std::string why;
    std::optional<double> q = parse_quantity(s->get(), u, why);
    if (!q) {
      error(why.rfind("wrong unit", 0) == 0 ? code("wrong-unit") : code("bad-value"), range(n),
            "'" + key + "': " + why);
      return false;
    }
    v = *q;
  } else if (const auto* i = n.as_integer()) {
    v = static_cast<double>(i->get());
  } else if (const auto* f = n.as_floating_point()) {
    v = f->get();
  } else {
    error(code("wrong-type"), range(n), "'" + key + "' must be a number" +
                                                (u.is_dimensionless() ? "" : " (SI: " + u.str() + ") or a string such as \"1 " + u.str() + "\""));
    return false;
  }
  if (!std::isfinite(v)) {
    error("non-finite-value", range(n), "'" + key + "' must be finite");
    return false;
  }
  if (positive && !(v > 0.0)) {
    error(code("bad-value"), range(n), "'" + key + "' must be positive");
    return false;
  }
  out = v;
  return true;
}
// A number (SI) or a string quantity in any unit, converted to SI, with
// the string's unit; `what` names it in a message.
bool TomlReader::any_quantity(const toml::node& n, const std::string& key, const std::string& what, double& out,
                              std::optional<Unit>& unit) {
  const auto* str = n.as_string();
  if (str == nullptr) return number_node(n, key, Unit::dimensionless(), out);
  std::string why;
  double value = 0.0;
  std::optional<ScaledUnit> u = split_quantity(str->get(), value, why);
  if (!u) {
    error(code("bad-value"), range(n), what + ": " + why);
    return false;
  }
  if (!std::isfinite(value * u->scale)) {
    error("non-finite-value", range(n), what + " must be finite");
    return false;
  }
  out = value * u->scale;
  unit = u->unit;
  return true;
}
bool TomlReader::boolean(TomlTable& r, const std::string& key, bool& out) {
  const toml::node* n = r.get(key);
  if (n == nullptr) return false;
  if (const auto* b = n->as_boolean()) {
    out = b->get();
    return true;
  }
  error(code("wrong-type"), range(*n), "'" + key + "' must be true or false");
  return false;
}
bool TomlReader::string(TomlTable& r, const std::string& key, Located<std::string>& out) {
  const toml::node* n = r.get(key);
  if (n == nullptr) return false;
  if (const auto* s = n->as_string()) {
    out = {s->get(), range(*n)};
    return true;
  }
  error(code("wrong-type"), range(*n), "'" + key + "' must be a string");
  return false;
}
// A file relative to the directory of the file that names it (the
// scenario's, or a patch's origin's), which must exist.
bool TomlReader::file(TomlTable& r, const std::string& key, Located<fs::path>& out) {
  Located<std::string> s;
  if (!string(r, key, s)) return false;
  const FileId from = s.where.begin.file;
  const fs::path dir = this->dir(from);
  const fs::path p = fs::path(s.value).is_absolute() ? fs::path(s.value) : dir / s.value;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    const std::string shown = dir.empty() ? "." : dir.string();
    error(code("missing-file"), s.where, "no file '" + s.value + "'",
          from == file_ ? "paths are relative to the " + kind_ + "'s directory '" + shown + "'"
                        : "paths in '" + sources_.path(from) + "' are relative to its directory '" + shown + "'");
    return false;
  }
  out = {p.lexically_normal(), s.where};
  return true;
}
bool TomlReader::vec3(TomlTable& r, const std::string& key, const Unit& u, Eigen::Vector3d& out) {
  const toml::node* n = r.get(key);
  if (n == nullptr) return false;
  const toml::array* a = n->as_array();
  if (a == nullptr || a->size() != 3) {
    error(code("wrong-type"), range(*n), "'" + key + "' must be an array of 3 numbers");
    return false;
  }
  Eigen::Vector3d v;
  for (std::size_t i = 0; i < 3; ++i)
    if (!number_node(*a->get(i), key, u, v[Eigen::Index(i)])) return false;
  out = v;
  return true;
}
// A direction: three numbers, not all zero, normalised.
void TomlReader::direction(TomlTable& r, const std::string& key, Eigen::Vector3d& out) {
  Eigen::Vector3d v;
  if (!vec3(r, key, Unit::dimensionless(), v)) return;
  if (!(v.norm() > 0.0)) error(code("bad-value"), range(*r.table().get(key)), "'" + key + "' must not be zero");
  else out = v.normalized();
}
// A sub-table or array of tables by key; reports a wrong type.
const toml::table* TomlReader::table(TomlTable& r, const std::string& key) {
  const toml::node* n = r.get(key);
  if (n == nullptr) return nullptr;
  if (const toml::table* t = n->as_table()) return t;
  error(code("wrong-type"), range(*n), "'" + key + "' must be a table ([" + key + "])");
  return nullptr;
}
std::vector<const toml::table*> TomlReader::tables(TomlTable& r, const std::string& key) {
  std::vector<const toml::table*> out;
  const toml::node* n = r.get(key);
  if (n == nullptr) return out;
  const toml::array* a = n->as_array();
  if (a != nullptr)
    for (const toml::node& e : *a)
      if (const toml::table* t = e.as_table()) out.push_back(t);
  if (a == nullptr || out.size() != a->size())
    error(code("wrong-type"), range(*n), "'" + key + "' must be an array of tables ([[" + key + "]])");
  return out;
}

void TomlReader::unknown_key(const std::string& section, const toml::key& key, const std::vector<std::string>& known) {
  std::string where = section.empty() ? "at the top level" : "in [" + section + "]";
  std::string note;
  if (auto s = closest_spelling(std::string(key.str()), known)) note = "did you mean '" + *s + "'?";
  else {
    note = "known keys " + where + ":";
    for (const std::string& k : known) note += " " + k;
  }
  error(code("unknown-key"), range(key.source()), "unknown key '" + std::string(key.str()) + "' " + where,
        note);
}

const std::vector<std::uint32_t>& TomlReader::line_starts(FileId file) {
  std::vector<std::uint32_t>& starts = line_starts_[file];
  if (starts.empty()) {
    const std::string_view text = sources_.text(file);
    starts.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts.push_back(static_cast<std::uint32_t>(i + 1));
  }
  return starts;
}
// Maps `copy` and its descendants to `where` (the value's own nodes when
// the shapes agree, else `where` itself).
void TomlReader::remember(const toml::node& copy, const toml::node& where) {
  patched_[&copy] = &where;
  const toml::array* a = copy.as_array();
  const toml::array* w = where.as_array();
  if (a == nullptr) return;
  for (std::size_t i = 0; i < a->size(); ++i)
    remember(*a->get(i), w != nullptr && w->size() == a->size() ? *w->get(i) : where);
}

}  // namespace bondc::closedloop
