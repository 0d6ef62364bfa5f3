#include <algorithm>
#include <cmath>
#include <filesystem>

#include "bondc/campaign/campaign.h"
#include "bondc/campaign/results.h"
#include "bondc/campaign/run_metrics.h"
#include "bondc/campaign/run_plan.h"
#include "bondc/closedloop/quantity.h"
#include "bondc/closedloop/toml_reader.h"
#include "support/spelling.h"

namespace bondc::campaign {
namespace fs = std::filesystem;
using closedloop::Located;
using closedloop::TomlTable;

namespace {

// "a.b[2].c": names of letters, digits and '_', each optionally indexed.
bool valid_key(const std::string& key) {
  std::size_t i = 0;
  auto name = [&] {
    const std::size_t start = i;
    while (i < key.size() && (std::isalnum(static_cast<unsigned char>(key[i])) || key[i] == '_')) ++i;
    return i > start;
  };
  while (true) {
    if (!name()) return false;
    if (i < key.size() && key[i] == '[') {
      const std::size_t start = ++i;
      while (i < key.size() && std::isdigit(static_cast<unsigned char>(key[i]))) ++i;
      if (i == start || i == key.size() || key[i] != ']') return false;
      ++i;
    }
    if (i == key.size()) return true;
    if (key[i++] != '.') return false;
  }
}

class Loader : public closedloop::TomlReader {
 public:
  Loader(FileId file, SourceManager& sources, DiagnosticEngine& diags) : TomlReader(file, sources, diags, "campaign") {}
  Campaign read(const toml::table& root);

 private:
  void read_dimension(const toml::table& t, Campaign& c);
  void read_limit(const toml::table& t, Campaign& c);
  // A bound (number or quantity) of a range, every component of `n`: its
  // values in the unit as written and that unit's text ("" for numbers).
  bool bound(const toml::node& n, const std::string& key, std::vector<double>& values, std::string& unit);
  bool integer(TomlTable& r, const std::string& key, std::int64_t low, std::int64_t& out) {
    const toml::node* n = r.get(key);
    if (n == nullptr) return false;
    const auto* i = n->as_integer();
    if (i == nullptr || i->get() < low) {
      error(code("bad-value"), range(*n), "'" + key + "' must be an integer of at least " + std::to_string(low));
      return false;
    }
    out = i->get();
    return true;
  }
};

// The unit text after the number of "<number> <unit>".
std::string unit_text(const std::string& quantity) {
  std::size_t i = 0;
  while (i < quantity.size() && quantity[i] == ' ') ++i;
  while (i < quantity.size() && quantity[i] != ' ') ++i;
  while (i < quantity.size() && quantity[i] == ' ') ++i;
  return quantity.substr(i);
}

bool Loader::bound(const toml::node& n, const std::string& key, std::vector<double>& values, std::string& unit) {
  std::vector<const toml::node*> parts;
  if (const toml::array* a = n.as_array()) {
    for (const toml::node& e : *a) parts.push_back(&e);
  } else {
    parts.push_back(&n);
  }
  if (parts.empty()) {
    error(code("wrong-type"), range(n), "'" + key + "' must be a number, a quantity or an array of them");
    return false;
  }
  for (const toml::node* p : parts) {
    double value = 0.0;
    std::optional<Unit> u;
    if (!any_quantity(*p, key, "'" + key + "'", value, u)) return false;
    const std::string text = p->as_string() ? unit_text(p->as_string()->get()) : "";
    if (p != parts.front() && text != unit) {
      error(code("wrong-unit"), range(*p), "'" + key + "': every component in one unit ('" + unit + "')");
      return false;
    }
    unit = text;
    // The value in the unit as written: the scenario checks the unit.
    std::string why;
    values.push_back(text.empty() ? value : value / closedloop::parse_unit_text(text, why)->scale);
  }
  return true;
}

void Loader::read_dimension(const toml::table& t, Campaign& c) {
  TomlTable r(t, "dimension", *this);
  Dimension d;
  d.where = &t;
  Located<std::string> key;
  if (string(r, "key", key)) d.keys.push_back(key.value);
  if (const toml::node* keys = r.get("keys")) {
    const toml::array* a = keys->as_array();
    for (std::size_t i = 0; a != nullptr && i < a->size(); ++i)
      if (const auto* s = a->get(i)->as_string()) d.keys.push_back(s->get());
    if (a == nullptr || a->empty() || d.keys.size() != a->size() + (key.value.empty() ? 0 : 1))
      error(code("wrong-type"), range(*keys), "'keys' must be a non-empty array of scenario keys");
  }
  if (d.keys.empty()) error(code("missing-key"), range(t), "a dimension needs 'key' (or 'keys'), the scenario key it sets");
  for (const std::string& k : d.keys)
    if (!valid_key(k))
      error(code("bad-key"), key.value == k ? key.where : range(*t.get("keys")), "'" + k + "' is not a scenario key",
            "keys are dotted names with optional indices of arrays of tables, e.g. plane[0].origin");
  Located<std::string> name;
  // The run selector's column is not `run`, results.csv's run index.
  d.name = string(r, "name", name)                          ? name.value
           : d.keys.empty()                                 ? ""
           : d.keys.front() == closedloop::kRunSelector ? "scenario_run"
                                                            : d.keys.front();
  const toml::node* values = r.get("values");
  const toml::node* grid = r.get("grid");
  const toml::node* uniform = r.get("uniform");
  if ((values != nullptr) + (grid != nullptr) + (uniform != nullptr) != 1) {
    error(code("missing-key"), range(t), "a dimension needs exactly one of 'values', 'grid' and 'uniform'");
  } else if (values != nullptr) {
    d.kind = Dimension::Kind::kList;
    const toml::array* a = values->as_array();
    if (a == nullptr || a->empty()) error(code("wrong-type"), range(*values), "'values' must be a non-empty array");
    for (std::size_t i = 0; a != nullptr && i < a->size(); ++i) {
      const toml::node& v = *a->get(i);
      if (d.keys.size() <= 1) {
        d.values.push_back({&v});
        continue;
      }
      const toml::array* tuple = v.as_array();
      if (tuple == nullptr || tuple->size() != d.keys.size()) {
        error(code("wrong-type"), range(v), "with " + std::to_string(d.keys.size()) +
                                                " keys, each value is an array of " + std::to_string(d.keys.size()));
        continue;
      }
      std::vector<const toml::node*> row;
      for (const toml::node& e : *tuple) row.push_back(&e);
      d.values.push_back(std::move(row));
    }
    // Every value gives the same columns (results.csv has one header).
    for (std::size_t i = 1; i < d.values.size(); ++i)
      for (std::size_t k = 0; k < d.keys.size() && k < d.values[i].size(); ++k) {
        std::vector<std::string> first, other;
        render_value(*d.values[0][k], first);
        render_value(*d.values[i][k], other);
        if (first.size() != other.size())
          error(code("wrong-type"), range(*d.values[i][k]),
                "every value of a dimension has the same shape (" + std::to_string(first.size()) + " component" +
                    (first.size() == 1 ? ")" : "s)"));
      }
  } else {
    const bool is_grid = grid != nullptr;
    d.kind = is_grid ? Dimension::Kind::kGrid : Dimension::Kind::kUniform;
    if (d.keys.size() > 1) error(code("bad-value"), range(t), "a grid or uniform dimension sets one key");
    const toml::node *low = nullptr, *high = nullptr;
    if (is_grid) {
      const toml::table* g = grid->as_table();
      if (g == nullptr) {
        error(code("wrong-type"), range(*grid), "'grid' must be a table { from = ..., to = ..., steps = N }");
      } else {
        TomlTable gr(*g, "dimension.grid", *this);
        low = gr.get("from");
        high = gr.get("to");
        std::int64_t steps = 0;
        if (integer(gr, "steps", 1, steps)) d.steps = static_cast<int>(std::min<std::int64_t>(steps, 1 << 20));
        else if (g->get("steps") == nullptr) error(code("missing-key"), range(*g), "'grid' needs 'steps'");
        gr.finish();
      }
    } else {
      const toml::array* u = uniform->as_array();
      if (u == nullptr || u->size() != 2) error(code("wrong-type"), range(*uniform), "'uniform' must be [low, high]");
      else low = u->get(0), high = u->get(1);
    }
    if (low != nullptr && high != nullptr) {
      std::string unit_low, unit_high;
      if (bound(*low, "from", d.low, unit_low) && bound(*high, "to", d.high, unit_high)) {
        d.unit = unit_low;
        if (unit_low != unit_high || d.low.size() != d.high.size())
          error(code("wrong-unit"), range(*high), "the range's ends must have the same shape and unit");
        else if (is_grid && d.low.size() != 1)
          error(code("wrong-type"), range(*low), "a grid is of numbers; sweep vectors with 'values' or 'uniform'");
        for (std::size_t i = 0; i < d.low.size() && i < d.high.size(); ++i)
          if (!(d.low[i] <= d.high[i])) error(code("bad-value"), range(*high), "a range's 'to' is below its 'from'");
      }
    } else if (is_grid && grid->as_table() != nullptr) {
      error(code("missing-key"), range(*grid), "'grid' needs 'from' and 'to'");
    }
  }
  r.finish();
  c.dimensions.push_back(std::move(d));
}

void Loader::read_limit(const toml::table& t, Campaign& c) {
  TomlTable r(t, "limit", *this);
  Limit l;
  l.where = &t;
  Located<std::string> metric;
  if (!string(r, "metric", metric)) {
    error(code("missing-key"), range(t), "a limit needs 'metric', one of the run metrics");
  } else if (!find_metric(metric.value)) {
    const std::vector<std::string> names = metric_names();
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    const auto near = closest_spelling(metric.value, names);
    error(code("bad-value"), metric.where, "unknown metric '" + metric.value + "'",
          near ? "did you mean '" + *near + "'?" : "one of: " + list);
  }
  l.metric = metric.value;
  for (const char* key : {"at_most", "at_least"}) {
    const toml::node* n = r.get(key);
    if (n == nullptr) continue;
    double v = 0.0;
    std::optional<Unit> unit;
    if (any_quantity(*n, key, std::string("'") + key + "'", v, unit)) (std::string(key) == "at_most" ? l.at_most : l.at_least) = v;
  }
  if (!l.at_most && !l.at_least && t.get("at_most") == nullptr && t.get("at_least") == nullptr)
    error(code("missing-key"), range(t), "a limit needs 'at_most' or 'at_least'");
  Located<std::string> scale;
  if (string(r, "scale_by", scale)) l.scale_by = scale.value;
  Located<std::string> run;
  if (string(r, "run", run)) {
    l.run = run.value;
    const Dimension* d = c.run_dimension();
    const bool listed = d != nullptr && d->kind == Dimension::Kind::kList &&
                        std::any_of(d->values.begin(), d->values.end(), [&](const auto& tuple) {
                          const auto* name = tuple.front()->as_string();
                          return name != nullptr && name->get() == run.value;
                        });
    if (!listed)
      error(code("bad-value"), run.where, "'" + run.value + "' is not a value of the campaign's run dimension",
            "a limit's 'run' names one of the values of the dimension with key = \"run\"");
  }
  r.finish();
  c.limits.push_back(std::move(l));
}

Campaign Loader::read(const toml::table& root) {
  Campaign c;
  c.file = fs::absolute(sources().path(file()));
  c.file_id = file();
  c.name = c.file.stem().string();
  TomlTable r(root, "", *this);
  Located<std::string> text;
  if (string(r, "name", text)) c.name = text.value;
  if (string(r, "description", text)) c.description = text.value;
  Located<fs::path> scenario;
  if (file(r, "scenario", scenario)) c.scenario = scenario.value;
  else if (root.get("scenario") == nullptr)
    error(code("missing-key"), range(root), "a campaign needs 'scenario', the scenario file it runs");
  std::int64_t n = 0;
  if (integer(r, "seed", 0, n)) c.seed = static_cast<std::uint64_t>(n);
  if (integer(r, "samples", 1, n)) c.samples = static_cast<int>(std::min<std::int64_t>(n, 1 << 24));
  for (const toml::table* t : tables(r, "dimension")) read_dimension(*t, c);
  for (const toml::table* t : tables(r, "limit")) read_limit(*t, c);
  if (const toml::table* t = table(r, "output")) {
    TomlTable o(*t, "output", *this);
    if (string(o, "dir", text)) c.out_dir = text.value;
    o.finish();
  }
  r.finish();
  if (c.out_dir.empty()) c.out_dir = c.name;
  std::vector<std::string> names = own_columns();
  const std::size_t reserved = names.size();
  for (const Dimension& d : c.dimensions) {
    const auto same = std::find(names.begin(), names.end(), d.name);
    if (same != names.end() && same - names.begin() < std::ptrdiff_t(reserved))
      error(code("bad-value"), range(*d.where), "a dimension named '" + d.name + "', a column of the results files",
            "give it another 'name'");
    else if (same != names.end())
      error(code("bad-value"), range(*d.where), "two dimensions are named '" + d.name + "'", "give one a 'name'");
    names.push_back(d.name);
  }
  const bool random = std::any_of(c.dimensions.begin(), c.dimensions.end(),
                                  [](const Dimension& d) { return d.kind == Dimension::Kind::kUniform; });
  if (c.samples > 1 && !random)
    error(code("bad-value"), range(root), "'samples' draws the uniform dimensions, and there is none");
  if (double(c.run_count()) > 1e8) error(code("bad-value"), range(root), "more than 10^8 runs");
  return c;
}

}  // namespace

const Dimension* Campaign::run_dimension() const {
  for (const Dimension& d : dimensions)
    if (d.keys.size() == 1 && d.keys.front() == closedloop::kRunSelector) return &d;
  return nullptr;
}

std::size_t Campaign::run_count() const {
  double runs = samples;
  for (const Dimension& d : dimensions)
    if (d.kind != Dimension::Kind::kUniform) runs *= double(d.size());
  return runs > 1e9 ? std::size_t(1e9) : std::size_t(runs);
}

std::optional<Campaign> load_campaign(const std::string& path, SourceManager& sources, DiagnosticEngine& diags) {
  std::string why;
  std::optional<FileId> file = sources.load(path, why);
  if (!file) {
    diags.error("campaign-missing-file", SourceRange{}, why);
    return std::nullopt;
  }
  Loader loader(*file, sources, diags);
  std::optional<toml::table> root = loader.parse();
  if (!root) return std::nullopt;
  auto document = std::make_shared<toml::table>(std::move(*root));
  Campaign c = loader.read(*document);
  c.document = std::move(document);
  if (diags.has_errors()) return std::nullopt;
  return c;
}

}  // namespace bondc::campaign
