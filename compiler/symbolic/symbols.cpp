#include "symbolic/symbols.h"

#include <algorithm>

namespace bondc::symbolic {

std::string identifier(const std::string& qualified) {
  std::string id = qualified;
  std::replace(id.begin(), id.end(), '.', '_');
  return id;
}

Symbols::Symbols(const ir::Graph& graph) {
  for (const ir::Param& p : graph.params) params_.emplace_back(identifier(p.name));
  for (const ir::Input& u : graph.inputs) inputs_.emplace_back(identifier(u.name));
  state_offset_.assign(graph.elements.size(), -1);
  for (std::size_t i = 0; i < graph.elements.size(); ++i) {
    const ir::Element& el = graph.elements[i];
    if (!el.state) continue;
    state_offset_[i] = static_cast<int>(states_.size());
    std::string base = identifier(el.name + "." + el.state->name);
    int n = std::max(el.dim, 1);
    for (int k = 0; k < n; ++k) {
      states_.emplace_back(n == 1 ? base : base + "_" + std::to_string(k));
      state_element_.push_back(static_cast<int>(i));
    }
  }
}

}  // namespace bondc::symbolic
