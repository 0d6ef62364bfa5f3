#include "emit/causality_report.h"

#include <algorithm>
#include <iomanip>
#include <optional>
#include <string>

#include "emit/json.h"

namespace bondc {
namespace {

const std::string& name_of(const ir::Graph& g, int element) {
  static const std::string kNone = "-";
  return element >= 0 ? g.elements[static_cast<std::size_t>(element)].name : kNone;
}

int setter_of(const ir::Graph& g, const Causality& c, int bond) {
  switch (c.effort_setter[static_cast<std::size_t>(bond)]) {
    case Causality::End::kTail: return g.bonds[static_cast<std::size_t>(bond)].tail;
    case Causality::End::kHead: return g.bonds[static_cast<std::size_t>(bond)].head;
    case Causality::End::kUnassigned: break;
  }
  return -1;
}

// "[N, N, N, N*m, N*m, N*m]": the units of a bond's components, or of
// their flows (W divided by each effort unit).
std::string unit_list(const ir::Bond& b, bool flow) {
  std::string out = "[";
  for (std::size_t k = 0; k < b.effort_units.size(); ++k)
    out += (k ? ", " : "") + (flow ? Unit::watt() / b.effort_units[k] : b.effort_units[k]).str();
  return out + "]";
}

// A bond's effort unit as one string: the unit, "mixed" when its components
// differ, "?" when some are unknown.
std::string single_unit(const ir::Bond& b, bool flow) {
  const Boxed<Unit>& u = flow ? b.flow_unit : b.effort_unit;
  if (u) return u->str();
  return b.effort_units.empty() ? "?" : "mixed";
}

bool is_derivative(const Causality& c, int e) {
  return std::find(c.derivative.begin(), c.derivative.end(), e) != c.derivative.end();
}

}  // namespace

void write_causality_json(std::ostream& out, const ir::Graph& g, const Causality& c) {
  JsonWriter w(out);
  w.begin_object();
  w.key("model").value(g.model);
  w.key("bonds").begin_array();
  for (std::size_t i = 0; i < g.bonds.size(); ++i) {
    const ir::Bond& b = g.bonds[i];
    int id = static_cast<int>(i);
    w.begin_object();
    w.key("id").value(id);
    w.key("name").value(b.name);
    w.key("tail").value(name_of(g, b.tail));
    w.key("head").value(name_of(g, b.head));
    w.key("dim").value(b.dim);
    Causality::End end = c.effort_setter[i];
    w.key("effort_set_by").value(end == Causality::End::kTail ? "tail" : end == Causality::End::kHead ? "head" : "none");
    w.key("effort_setter").value(name_of(g, setter_of(g, c, id)));
    w.key("stroke_at").value(name_of(g, c.stroke_element(g, id)));
    static const char* const kPhases[] = {"source", "storage", "arbitrary"};
    w.key("assigned_in").value(kPhases[static_cast<int>(c.phase[i])]);
    w.key("effort_unit").value(single_unit(b, false));
    w.key("flow_unit").value(single_unit(b, true));
    for (bool flow : {false, true}) {
      w.key(flow ? "flow_units" : "effort_units").begin_array();
      for (const Unit& u : b.effort_units) w.value((flow ? Unit::watt() / u : u).str());
      w.end_array();
    }
    w.end_object();
  }
  w.end_array();
  w.key("storage").begin_array();
  for (std::size_t e = 0; e < g.elements.size(); ++e) {
    const ir::Element& el = g.elements[e];
    if (!ir::is_storage(el.kind)) continue;
    w.begin_object();
    w.key("element").value(el.name);
    w.key("kind").value(ir::display_kind(el));
    w.key("causality").value(is_derivative(c, static_cast<int>(e)) ? "derivative" : "integral");
    w.end_object();
  }
  w.end_array();
  w.key("algebraic_loops").begin_array();
  for (const Causality::AlgebraicLoop& loop : c.algebraic_loops) {
    w.begin_object();
    w.key("resistor").value(name_of(g, loop.resistor));
    w.key("bonds").begin_array();
    for (int b : loop.bonds) w.value(g.bonds[static_cast<std::size_t>(b)].name);
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.key("summary").begin_object();
  w.key("integral").value(static_cast<int>(c.integral.size()));
  w.key("derivative").value(static_cast<int>(c.derivative.size()));
  w.key("algebraic_loops").value(static_cast<int>(c.algebraic_loops.size()));
  w.key("conflicts").value(c.conflicts);
  w.end_object();
  w.end_object();
  w.finish();
}

void write_causality_text(std::ostream& out, const ir::Graph& g, const Causality& c) {
  out << "model " << g.model << ": " << g.elements.size() << " elements, " << g.bonds.size() << " bonds\n";
  std::size_t width = 4;
  for (const ir::Bond& b : g.bonds) width = std::max(width, b.name.size());
  for (std::size_t i = 0; i < g.bonds.size(); ++i) {
    const ir::Bond& b = g.bonds[i];
    int id = static_cast<int>(i);
    out << "  " << std::left << std::setw(int(width)) << b.name << "  " << name_of(g, b.tail) << " -> "
        << name_of(g, b.head);
    if (b.dim > 1) out << " [" << b.dim << "]";
    out << "   effort set by " << name_of(g, setter_of(g, c, id));
    if (b.effort_unit) out << "   (" << b.effort_unit->str() << ", " << b.flow_unit->str() << ")";
    else if (!b.effort_units.empty()) out << "   (" << unit_list(b, false) << ", " << unit_list(b, true) << ")";
    out << '\n';
  }
  out << "storage: " << c.integral.size() << " integral, " << c.derivative.size() << " derivative";
  if (!c.derivative.empty()) {
    out << " (";
    for (std::size_t i = 0; i < c.derivative.size(); ++i) out << (i ? ", " : "") << name_of(g, c.derivative[i]);
    out << ")";
  }
  out << "\nalgebraic loops: " << c.algebraic_loops.size() << "\nconflicts: " << c.conflicts << '\n';
}

}  // namespace bondc
