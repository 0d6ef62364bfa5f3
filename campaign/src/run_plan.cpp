#include "bondc/campaign/run_plan.h"

#include <cstdint>
#include <memory>
#include <type_traits>

#include "bondc/closedloop/quantity.h"
#include "bondc/experiments/table.h"

namespace bondc::campaign {

namespace {

// SplitMix64 (Steele, Lea and Flood 2014): a counter-based generator, so a
// run's numbers depend on (seed, run, dimension, component) only.
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double uniform01(std::uint64_t seed, std::size_t run, std::size_t dimension, std::size_t component) {
  const std::uint64_t h = splitmix(splitmix(splitmix(seed) ^ run) ^ (dimension << 32 | component));
  return double(h >> 11) * 0x1.0p-53;
}

std::shared_ptr<const toml::node> copy(const toml::node& n) {
  return n.visit([](const auto& v) -> std::shared_ptr<const toml::node> {
    return std::make_shared<std::remove_cv_t<std::remove_reference_t<decltype(v)>>>(v);
  });
}

// A number in the unit as written: a plain number, or "<v> <unit>".
std::shared_ptr<const toml::node> number(double v, const std::string& unit) {
  if (unit.empty()) return std::make_shared<toml::value<double>>(v);
  return std::make_shared<toml::value<std::string>>(experiments::format_number(v) + " " + unit);
}

std::shared_ptr<const toml::node> numbers(const std::vector<double>& v, const std::string& unit) {
  if (v.size() == 1) return number(v.front(), unit);
  auto a = std::make_shared<toml::array>();
  for (double x : v) a->push_back(*number(x, unit));
  return a;
}

std::vector<std::string> suffixes(std::size_t n) {
  if (n == 1) return {""};
  if (n == 3) return {"_x", "_y", "_z"};
  std::vector<std::string> s;
  for (std::size_t i = 0; i < n; ++i) s.push_back("_" + std::to_string(i + 1));
  return s;
}

std::string last_part(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

void render_value(const toml::node& value, std::vector<std::string>& out) {
  if (const toml::array* a = value.as_array()) {
    for (const toml::node& e : *a) render_value(e, out);
  } else if (const auto* s = value.as_string()) {
    double v = 0.0;
    std::string why;
    if (const auto u = closedloop::split_quantity(s->get(), v, why)) out.push_back(experiments::format_number(v * u->scale));
    else {
      std::string quoted = "\"";
      for (char ch : s->get()) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      out.push_back(quoted + "\"");
    }
  } else if (const auto* i = value.as_integer()) {
    out.push_back(std::to_string(i->get()));
  } else if (const auto* f = value.as_floating_point()) {
    out.push_back(experiments::format_number(f->get()));
  } else if (const auto* b = value.as_boolean()) {
    out.push_back(b->get() ? "1" : "0");
  } else {
    out.push_back("\"\"");
  }
}

std::vector<std::string> dimension_columns(const Campaign& c, std::vector<std::size_t>* widths) {
  std::vector<std::string> columns;
  for (const Dimension& d : c.dimensions) {
    const std::size_t before = columns.size();
    for (std::size_t k = 0; k < d.keys.size(); ++k) {
      std::vector<std::string> texts;
      if (d.kind == Dimension::Kind::kList) render_value(*d.values.front()[k], texts);
      else texts.resize(d.low.size());
      const std::string base = d.keys.size() > 1 ? d.name + "_" + last_part(d.keys[k]) : d.name;
      for (const std::string& s : suffixes(texts.size())) columns.push_back(base + s);
    }
    if (widths) widths->push_back(columns.size() - before);
  }
  return columns;
}

RunPoint run_point(const Campaign& c, std::size_t index) {
  RunPoint p;
  p.index = index;
  std::size_t grid = index / std::size_t(c.samples);
  // Mixed radix, the last list or grid dimension varying fastest.
  std::vector<std::size_t> digit(c.dimensions.size(), 0);
  for (std::size_t i = c.dimensions.size(); i-- > 0;) {
    const Dimension& d = c.dimensions[i];
    if (d.kind == Dimension::Kind::kUniform) continue;
    digit[i] = grid % d.size();
    grid /= d.size();
  }
  for (std::size_t i = 0; i < c.dimensions.size(); ++i) {
    const Dimension& d = c.dimensions[i];
    std::vector<std::shared_ptr<const toml::node>> values;
    if (d.kind == Dimension::Kind::kList) {
      for (const toml::node* v : d.values[digit[i]]) values.push_back(copy(*v));
    } else {
      std::vector<double> v(d.low.size());
      for (std::size_t k = 0; k < v.size(); ++k) {
        const double s = d.kind == Dimension::Kind::kGrid
                             ? (d.steps > 1 ? double(digit[i]) / double(d.steps - 1) : 0.0)
                             : uniform01(c.seed, index, i, k);
        v[k] = d.low[k] + s * (d.high[k] - d.low[k]);
      }
      values.push_back(numbers(v, d.unit));
    }
    for (std::size_t k = 0; k < d.keys.size(); ++k) {
      render_value(*values[k], p.columns);
      // Reported at the value in the campaign file (a list's own value).
      const toml::node* where = d.kind == Dimension::Kind::kList ? d.values[digit[i]][k] : d.where;
      p.patches.push_back({d.keys[k], values[k], where, c.file_id});
    }
  }
  return p;
}

}  // namespace bondc::campaign
