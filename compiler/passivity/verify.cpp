#include "passivity/verify.h"

#include <algorithm>

#include "passivity/checks.h"

namespace bondc::passivity {

Report verify_passivity(const ir::Graph& graph, const symbolic::Symbols& symbols, const equations::Equations& eq) {
  Context cx = make_context(graph, symbols, eq);
  Report report;
  // The environment's ports; a source that reads a state is an obstacle instead.
  // A controller element is storage, not the environment, except that a
  // spring's moving equilibrium supplies energy: the trajectory is a port.
  for (std::size_t p = 0; p < eq.ports.size(); ++p) {
    const equations::ControllerTerms* c = eq.controller_of(eq.ports[p].element);
    if (!eq.ports[p].state_modulated && (!c || c->moving)) report.ports.push_back(int(p));
  }

  check_power_continuity(cx, report);
  // The pH matrix test comes second in the report but depends on the
  // resistors: run those into a separate report first.
  Report elements;
  for (const equations::ExternalPort& port : eq.ports)
    if (graph.elements[std::size_t(port.element)].kind != ir::ElementKind::kPort && !port.controller)
      check_source(cx, port, elements);
  for (const equations::ControllerTerms& c : eq.controllers) check_controller_element(cx, c, elements);
  for (std::size_t i = 0; i < graph.elements.size(); ++i)
    if (ir::is_storage(graph.elements[i].kind)) check_storage(cx, int(i), elements);
  for (std::size_t i = 0; i < graph.elements.size(); ++i)
    if (graph.elements[i].kind == ir::ElementKind::kR && graph.elements[i].controller == ir::ControllerKind::kNone)
      check_resistor(cx, int(i), elements);

  auto proved = [](const Check& c) { return c.status == Status::kProved; };
  bool rest_proved = std::all_of(report.checks.begin(), report.checks.end(), proved) &&
                     std::all_of(elements.checks.begin(), elements.checks.end(), [&](const Check& c) {
                       return c.subject != Check::Subject::kResistor || proved(c);
                     });
  check_ph_form(cx, rest_proved, report);

  report.checks.insert(report.checks.end(), elements.checks.begin(), elements.checks.end());
  report.findings.insert(report.findings.end(), elements.findings.begin(), elements.findings.end());
  report.guarded = std::move(elements.guarded);
  report.verdict = report.obstacle_count() ? Verdict::kNotProved
                   : report.guarded.empty() ? Verdict::kPassive
                                            : Verdict::kPassiveWithGuard;
  return report;
}

}  // namespace bondc::passivity
