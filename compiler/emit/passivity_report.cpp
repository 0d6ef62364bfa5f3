#include "emit/passivity_report.h"

#include <algorithm>
#include <iomanip>
#include <set>

#include "emit/json.h"
#include "support/diagnostics.h"
#include "symbolic/canonical.h"

namespace bondc {
namespace {

using passivity::Check;
using passivity::Report;

std::string subject(const ir::Graph& g, const Check& c) {
  std::string s = passivity::subject_name(c.subject);
  return c.element >= 0 ? s + " " + g.elements[std::size_t(c.element)].name : s;
}

void location(JsonWriter& w, const SourceManager& sources, SourceRange range) {
  if (!range.valid()) return;
  LineColumn lc = sources.line_column(range.begin);
  w.key("file").value(sources.path(range.begin.file));
  w.key("line").value(int(lc.line));
  w.key("column").value(int(lc.column));
}

}  // namespace

void write_passivity_text(std::ostream& out, const SourceManager& sources, const ir::Graph& g,
                          const equations::Equations& eq, const Report& report) {
  DiagnosticEngine printer(sources);
  for (const Diagnostic& d : report.findings) printer.print(out, d);

  out << "passivity of model '" << g.model << "' with respect to ";
  if (report.ports.empty()) out << "no external ports (none declared)";
  for (std::size_t k = 0; k < report.ports.size(); ++k) {
    const equations::ExternalPort& p = eq.ports[std::size_t(report.ports[k])];
    out << (k ? ", " : "its external ports: ") << p.name;
    // A controller element listed as a port is a spring's moving equilibrium.
    out << (p.controller ? ".reference (the moving equilibrium)" : p.effort_in ? " (effort in)" : " (flow in)");
  }
  out << "\n";
  std::size_t width = 0;
  for (const Check& c : report.checks) width = std::max(width, subject(g, c).size());
  for (const Check& c : report.checks)
    out << "  " << std::left << std::setw(int(width + 2)) << subject(g, c) << std::setw(12)
        << passivity::status_name(c.status) << c.detail << "\n";

  out << "verdict: " << passivity::verdict_name(report.verdict);
  if (report.verdict == passivity::Verdict::kNotProved) {
    std::size_t n = report.obstacle_count();
    out << " (" << n << (n == 1 ? " obstacle" : " obstacles") << ")";
  } else if (report.verdict == passivity::Verdict::kPassiveWithGuard) {
    std::set<int> guards;
    for (const auto& s : report.guarded) guards.insert(s.guard);
    std::string sep = " (";
    for (int k : guards) {
      const ir::Guard& guard = g.guards[std::size_t(k)];
      out << sep << (guard.kind == ir::GuardKind::kTank ? "energy tank " : "passivity check ") << guard.name;
      sep = ", ";
    }
    out << ")";
  }
  out << "\n";
}

void write_passivity_json(std::ostream& out, const SourceManager& sources, const ir::Graph& g,
                          const equations::Equations& eq, const Report& report) {
  JsonWriter w(out);
  w.begin_object();
  w.key("model").value(g.model);
  w.key("verdict").value(passivity::verdict_name(report.verdict));
  w.key("ports").begin_array();
  for (int p : report.ports) {
    const equations::ExternalPort& port = eq.ports[std::size_t(p)];
    w.begin_object().key("element").value(port.name);
    if (port.controller)
      w.key("supplies").value("moving equilibrium");
    else
      w.key("imposes").value(port.effort_in ? "effort" : "flow");
    w.end_object();
  }
  w.end_array();
  w.key("checks").begin_array();
  for (const Check& c : report.checks) {
    w.begin_object().key("check").value(passivity::subject_name(c.subject));
    if (c.element >= 0) w.key("element").value(g.elements[std::size_t(c.element)].name);
    w.key("result").value(passivity::status_name(c.status)).key("detail").value(c.detail);
    w.end_object();
  }
  w.end_array();
  w.key("guards").begin_array();
  for (std::size_t t = 0; t < g.guards.size(); ++t) {
    const ir::Guard& guard = g.guards[t];
    w.begin_object().key("name").value(guard.name);
    if (guard.kind == ir::GuardKind::kTank) {
      w.key("kind").value("tank").key("x0").value(guard.x0);
      w.key("T_min").value(guard.T_min).key("T_max").value(guard.T_max);
    } else {
      w.key("kind").value("passivity_check").key("budget_max").value(guard.budget_max);
    }
    w.key("storages").begin_array();
    for (const passivity::GuardedStorage& s : report.guarded) {
      if (s.guard != int(t)) continue;
      w.begin_object().key("element").value(g.elements[std::size_t(s.element)].name);
      w.key("modulations").begin_array();
      for (const passivity::Modulation& m : s.modulations)
        w.begin_object().key("signal").value(symbolic::canonical_string(m.symbol)).key("dH").value(symbolic::canonical_string(m.dH)).end_object();
      w.end_array().end_object();
    }
    w.end_array().end_object();
  }
  w.end_array();
  w.key("findings").begin_array();
  for (const Diagnostic& d : report.findings) {
    w.begin_object().key("severity").value(d.severity == Severity::Warning ? "warning" : "note");
    w.key("code").value(d.code).key("message").value(d.message);
    location(w, sources, d.range);
    w.key("notes").begin_array();
    for (const Note& n : d.notes) {
      w.begin_object().key("message").value(n.message);
      location(w, sources, n.range);
      w.end_object();
    }
    w.end_array().end_object();
  }
  w.end_array();
  w.end_object();
  w.finish();
}

}  // namespace bondc
