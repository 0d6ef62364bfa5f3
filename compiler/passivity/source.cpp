// Sources: the environment's ports, unless a source computes its value from
// the model's own states (an effort-only or flow-only modulation).

#include <set>

#include "passivity/checks.h"

namespace bondc::passivity {
namespace {

void states_read(const ir::Expr& e, std::set<int>& out) {
  if (e.kind == ir::Expr::Kind::kState) out.insert(e.index);
  for (const ir::Expr& a : e.args) states_read(a, out);
}

}  // namespace

void check_source(const Context& cx, const equations::ExternalPort& port, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(port.element)];
  const char* variable = port.effort_in ? "effort" : "flow";
  if (!port.state_modulated) {
    out.checks.push_back({Check::Subject::kSource, port.element, Status::kProved,
                          std::string(variable) + " imposed by the environment"});
    return;
  }
  std::set<int> read;
  if (el.law) states_read(*el.law, read);
  std::string names;
  for (int s : read) {
    const ir::Element& owner = cx.graph.elements[std::size_t(s)];
    names += (names.empty() ? "'" : ", '") + owner.name + "." + owner.state->name + "'";
  }
  out.checks.push_back({Check::Subject::kSource, port.element, Status::kNotProved,
                        std::string(variable) + " computed from " + names});
  Diagnostic& d = out.obstacle("passivity-state-modulated-source", el.law_range,
                               "source '" + el.name + "' computes its " + variable + " from " + names +
                                   ": a modulation of the " + variable + " alone is not power continuous");
  add_note(d, std::string("its ") + variable + " follows the state while the " +
                  (port.effort_in ? "flow" : "effort") + " at its port goes unused, so the power e*f it injects "
                  "is supplied through no port");
  add_note(d, "model the feedback as a storage or a resistor behind a power-continuous two-port (TF, GY, MTF, MGY)");
}

}  // namespace bondc::passivity
