#include "passivity/modulation.h"

#include "symbolic/lower.h"

namespace bondc::passivity {

std::optional<GiNaC::ex> storage_energy(const ir::Graph& graph, const symbolic::Symbols& symbols, int element) {
  const ir::Element& el = graph.elements[std::size_t(element)];
  if (!ir::is_storage(el.kind) || !el.law) return std::nullopt;
  symbolic::LowerContext cx;
  cx.symbols = &symbols;
  symbolic::Lowered H = symbolic::lower(*el.law, cx);
  if (!H.value || !symbolic::is_scalar(*H.value)) return std::nullopt;
  return symbolic::scalar(*H.value);
}

std::vector<Modulation> storage_modulations(const ir::Graph& graph, const symbolic::Symbols& symbols, int element) {
  std::vector<Modulation> out;
  auto H = storage_energy(graph, symbols, element);
  if (!H) return out;
  // H's symbols once: a test per signal would walk H once per state of the model.
  GiNaC::exset held;
  for (auto it = H->preorder_begin(); it != H->preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) held.insert(*it);
  auto add = [&](Modulation::Signal kind, int index, const GiNaC::realsymbol& s) {
    if (held.count(s)) out.push_back({kind, index, s, H->diff(s)});
  };
  for (std::size_t i = 0; i < graph.inputs.size(); ++i) add(Modulation::Signal::kInput, int(i), symbols.input(int(i)));
  add(Modulation::Signal::kTime, -1, symbols.time());
  for (int k = 0; k < symbols.state_count(); ++k)
    if (symbols.state_element(k) != element) add(Modulation::Signal::kState, k, symbols.state_at(k));
  return out;
}

}  // namespace bondc::passivity
