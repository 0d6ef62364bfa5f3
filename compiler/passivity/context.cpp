#include <algorithm>
#include <limits>
#include <sstream>

#include "passivity/checks.h"
#include "symbolic/canonical.h"

namespace bondc::passivity {

Context make_context(const ir::Graph& graph, const symbolic::Symbols& symbols, const equations::Equations& eq) {
  Context cx{graph, symbols, eq, {}};
  for (std::size_t p = 0; p < graph.params.size(); ++p) {
    const ir::Param& param = graph.params[p];
    Interval range = param.has_range ? Interval{param.lower, param.upper} : Interval::point(param.value);
    // A range that holds no real number (NaN, [inf, inf]) assumes nothing.
    bool real = range.lo <= range.hi && range.lo < std::numeric_limits<double>::infinity() &&
                range.hi > -std::numeric_limits<double>::infinity();
    cx.domain.set_parameter(symbols.param(int(p)), real ? range : Interval::entire());
  }
  cx.domain.set(symbols.time(), {0, std::numeric_limits<double>::infinity()});
  return cx;
}

std::string text(const GiNaC::ex& e) { return symbolic::canonical_string(e); }

std::string text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string assumptions(const Context& cx, const GiNaC::ex& e) {
  GiNaC::exset seen;
  std::vector<std::string> items;
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!GiNaC::is_a<GiNaC::symbol>(*it) || !seen.insert(*it).second) continue;
    std::string name = GiNaC::ex_to<GiNaC::symbol>(*it).get_name();
    std::string item = name + ": any value";
    for (std::size_t p = 0; p < cx.graph.params.size(); ++p) {
      if (!it->is_equal(cx.symbols.param(int(p)))) continue;
      const ir::Param& param = cx.graph.params[p];
      item = param.has_range ? name + " in " + ir::range_text(param)
                             : name + " = " + text(param.value) + " (no range declared)";
    }
    for (std::size_t u = 0; u < cx.graph.inputs.size(); ++u)
      if (it->is_equal(cx.symbols.input(int(u)))) item = name + ": any value (an input)";
    for (int k = 0; k < cx.symbols.state_count(); ++k)
      if (it->is_equal(cx.symbols.state_at(k))) item = name + ": any value (a state)";
    if (it->is_equal(cx.symbols.time())) item = "t >= 0";
    items.push_back(item);
  }
  std::sort(items.begin(), items.end());
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out.empty() ? "no symbols" : out;
}

void add_witness_notes(const Context& cx, Diagnostic& d, const Witness& w, const std::string& what) {
  for (const auto& [p, v] : w.moved) {
    const ir::Param& param = cx.graph.params[std::size_t(p)];
    add_note(d, param.range,
             "with '" + param.name + "' = " + text(v) + ", the " + (v == param.lower ? "lower" : "upper") +
                 " end of its declared range " + ir::range_text(param));
  }
  add_note(d, (w.moved.empty() ? "at the parameters' values, " : std::string("there, ")) + what + " " +
                  text(w.expression) + " = " + text(GiNaC::ex_to<GiNaC::numeric>(w.value).to_double()) + " < 0");
}

}  // namespace bondc::passivity
