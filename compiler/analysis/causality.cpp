#include "analysis/causality.h"

#include <string>

namespace bondc {
namespace {

using ir::ElementKind;
using End = Causality::End;
using Phase = Causality::Phase;

class Scap {
 public:
  Scap(const ir::Graph& g, DiagnosticEngine& diags) : g_(g), diags_(diags) {
    const std::size_t nb = g.bonds.size(), ne = g.elements.size();
    c_.effort_setter.assign(nb, End::kUnassigned);
    c_.origin.assign(nb, -1);
    c_.phase.assign(nb, Phase::kSource);
    assigned_.assign(ne, 0);
    imposes_.assign(ne, 0);
    settled_.assign(ne, false);
  }

  Causality run() {
    // 1. Sources and ports with declared causality.
    for (std::size_t e = 0; e < g_.elements.size(); ++e) {
      const ir::Element& el = g_.elements[e];
      bool fixed = el.kind == ElementKind::kSe || el.kind == ElementKind::kSf ||
                   (el.kind == ElementKind::kPort && el.port_causality != ir::PortCausality::kFree);
      if (fixed) choose(static_cast<int>(e), fixed_sets_effort(el), Phase::kSource);
    }
    // 2. Storage: integral causality where free (C sets the effort, I receives it).
    for (std::size_t e = 0; e < g_.elements.size(); ++e) {
      const ir::Element& el = g_.elements[e];
      if (ir::is_storage(el.kind)) choose(static_cast<int>(e), el.kind == ElementKind::kC, Phase::kStorage);
    }
    // 3. Free ports (the environment sets the flow unless propagation decided),
    //    then resistors in their law's natural causality; a resistor still free
    //    here closes an algebraic loop.
    for (std::size_t e = 0; e < g_.elements.size(); ++e)
      if (g_.elements[e].kind == ElementKind::kPort) choose(static_cast<int>(e), false, Phase::kArbitrary);
    for (std::size_t e = 0; e < g_.elements.size(); ++e) {
      const ir::Element& el = g_.elements[e];
      if (el.kind != ElementKind::kR || el.bonds[0] < 0 || is_assigned(el.bonds[0])) continue;
      std::size_t before = trail_.size();
      choose(static_cast<int>(e), el.law_kind != ir::LawKind::kFlow, Phase::kArbitrary);
      c_.algebraic_loops.push_back({static_cast<int>(e), {trail_.begin() + long(before), trail_.end()}});
    }
    // Anything left is a loop of junctions and two-ports only.
    for (std::size_t b = 0; b < g_.bonds.size(); ++b)
      if (!is_assigned(static_cast<int>(b))) {
        assign(static_cast<int>(b), End::kTail, g_.bonds[b].tail, Phase::kArbitrary);
        propagate();
      }
    classify_storage();
    return std::move(c_);
  }

 private:
  static bool fixed_sets_effort(const ir::Element& el) {
    return el.kind == ElementKind::kSe ||
           (el.kind == ElementKind::kPort && el.port_causality == ir::PortCausality::kEffortIn);
  }

  bool is_assigned(int b) const { return c_.effort_setter[static_cast<std::size_t>(b)] != End::kUnassigned; }

  // Gives a one-port element its causality if its bond is still free.
  void choose(int e, bool sets_effort, Phase phase) {
    int b = g_.elements[static_cast<std::size_t>(e)].bonds[0];
    if (b < 0 || is_assigned(b)) return;
    origin_ = e;
    const ir::Bond& bond = g_.bonds[static_cast<std::size_t>(b)];
    bool tail = bond.tail == e;
    assign(b, sets_effort == tail ? End::kTail : End::kHead, e, phase);
    propagate();
  }

  void assign(int b, End setter, int origin, Phase phase) {
    auto ub = static_cast<std::size_t>(b);
    c_.effort_setter[ub] = setter;
    c_.origin[ub] = origin_ >= 0 ? origin_ : origin;
    c_.phase[ub] = phase;
    phase_ = phase;
    trail_.push_back(b);
    const ir::Bond& bond = g_.bonds[ub];
    for (int e : {bond.tail, bond.head}) {
      auto ue = static_cast<std::size_t>(e);
      ++assigned_[ue];
      if (c_.sets_effort(g_, b, e)) ++imposes_[ue];
      work_.push_back(e);
    }
  }

  // Assigns bond b so that element e sets (or receives) its effort.
  void force(int e, int b, bool e_sets_effort) {
    const ir::Bond& bond = g_.bonds[static_cast<std::size_t>(b)];
    bool tail = bond.tail == e;
    assign(b, e_sets_effort == tail ? End::kTail : End::kHead, e, phase_);
  }

  void propagate() {
    while (!work_.empty()) {
      int e = work_.back();
      work_.pop_back();
      settle(e);
    }
    origin_ = -1;
  }

  // Applies the causal rule of element e after one of its bonds was assigned.
  void settle(int e) {
    auto ue = static_cast<std::size_t>(e);
    if (settled_[ue]) return;
    const ir::Element& el = g_.elements[ue];
    const int n = static_cast<int>(el.bonds.size());
    const int a = assigned_[ue], m = imposes_[ue], u = n - a;
    switch (el.kind) {
      case ElementKind::kZero: {  // the junction sets the effort on all bonds but one
        int received = a - m;
        if (received > 1) return conflict(e, "more than one bond sets the effort of 0-junction '" + el.name +
                                                 "'; a 0-junction takes its effort from exactly one bond");
        if (received == 0 && u == 0)
          return conflict(e, "no bond sets the effort of 0-junction '" + el.name + "'");
        if (received == 1 && u > 0) return force_rest(e, true);
        if (received == 0 && u == 1) return force_rest(e, false);
        return;
      }
      case ElementKind::kOne: {  // the junction sets the effort on exactly one bond
        if (m > 1) return conflict(e, "more than one bond sets the flow of 1-junction '" + el.name +
                                          "'; a 1-junction takes its flow from exactly one bond", kFlow);
        if (m == 0 && u == 0) return conflict(e, "no bond sets the flow of 1-junction '" + el.name + "'", kFlow);
        if (m == 1 && u > 0) return force_rest(e, false);
        if (m == 0 && u == 1) return force_rest(e, true);
        return;
      }
      case ElementKind::kTF:
      case ElementKind::kMTF:  // effort passes through: set on exactly one side
        if (a == 1 && el.bonds[0] >= 0 && el.bonds[1] >= 0) return force_rest(e, m == 0);
        if (a == 2 && m != 1) return conflict(e, std::string(ir::kind_name(el.kind)) + " '" + el.name +
                                                     "' must take the effort on one port and set it on the other");
        return;
      case ElementKind::kGY:
      case ElementKind::kMGY:  // flow in, effort out: set on both sides or neither
        if (a == 1 && el.bonds[0] >= 0 && el.bonds[1] >= 0) return force_rest(e, m == 1);
        if (a == 2 && m == 1) return conflict(e, std::string(ir::kind_name(el.kind)) + " '" + el.name +
                                                     "' must set the effort on both ports or on neither");
        return;
      case ElementKind::kSe:
        if (a == 1 && m == 0) return conflict(e, "effort source '" + el.name + "' cannot set its effort: it is already set");
        return;
      case ElementKind::kSf:
        if (a == 1 && m == 1)
          return conflict(e, "flow source '" + el.name + "' cannot set its flow: it is already set", kFlow);
        return;
      case ElementKind::kPort:
        if (a == 1 && el.port_causality != ir::PortCausality::kFree && (m == 1) != fixed_sets_effort(el))
          return conflict(e, "port '" + el.name + "' is declared " +
                                 (fixed_sets_effort(el) ? "effort_in" : "flow_in") + ", but its " +
                                 (fixed_sets_effort(el) ? "effort" : "flow") + " is already set inside the model",
                          fixed_sets_effort(el) ? kEffort : kFlow);
        return;
      case ElementKind::kC:
      case ElementKind::kI:
      case ElementKind::kR: return;  // any causality; storage classified at the end
    }
  }

  // Assigns every unassigned bond of e, with e setting the effort or not.
  void force_rest(int e, bool e_sets_effort) {
    settled_[static_cast<std::size_t>(e)] = true;
    for (int b : g_.elements[static_cast<std::size_t>(e)].bonds)
      if (b >= 0 && !is_assigned(b)) force(e, b, e_sets_effort);
  }

  // The variable a conflict is about; the notes say who sets it on each bond.
  enum Variable { kEffort, kFlow };

  void conflict(int e, const std::string& message, Variable variable = kEffort) {
    auto ue = static_cast<std::size_t>(e);
    settled_[ue] = true;
    ++c_.conflicts;
    const ir::Element& el = g_.elements[ue];
    auto d = diags_.error("causal-conflict", el.name_range, "causal conflict: " + message);
    for (int b : el.bonds) {
      if (b < 0 || !is_assigned(b)) continue;
      const ir::Bond& bond = g_.bonds[static_cast<std::size_t>(b)];
      // One end sets the effort, the other the flow.
      bool tail_sets_effort = c_.sets_effort(g_, b, bond.tail);
      int setter = tail_sets_effort == (variable == kEffort) ? bond.tail : bond.head;
      int origin = c_.origin[static_cast<std::size_t>(b)];
      std::string note = std::string(variable == kEffort ? "the effort" : "the flow") + " on bond '" + bond.name +
                         "' is set by '" +
                         g_.elements[static_cast<std::size_t>(setter)].name + "'";
      if (origin >= 0 && origin != setter)
        note += ", which follows from '" + g_.elements[static_cast<std::size_t>(origin)].name + "'";
      d.note(bond.range, note);
    }
  }

  void classify_storage() {
    for (std::size_t e = 0; e < g_.elements.size(); ++e) {
      const ir::Element& el = g_.elements[e];
      if (!ir::is_storage(el.kind) || el.bonds[0] < 0) continue;
      int b = el.bonds[0];
      bool sets = c_.sets_effort(g_, b, static_cast<int>(e));
      bool integral = (el.kind == ElementKind::kC) == sets;
      (integral ? c_.integral : c_.derivative).push_back(static_cast<int>(e));
      if (integral) continue;
      int origin = c_.origin[static_cast<std::size_t>(b)];
      auto d = diags_.warning("derivative-causality", el.name_range,
                              "storage element '" + el.name + "' is in derivative causality; its state depends on others");
      if (origin >= 0 && origin != static_cast<int>(e)) {
        const ir::Element& o = g_.elements[static_cast<std::size_t>(origin)];
        d.note(o.name_range, "its " + std::string(el.kind == ElementKind::kC ? "effort" : "flow") +
                                 " is imposed through the junction structure by '" + o.name + "'");
      }
      d.note("the equations become a DAE (or the state can be eliminated by hand)");
    }
    for (const Causality::AlgebraicLoop& loop : c_.algebraic_loops) {
      const ir::Element& r = g_.elements[static_cast<std::size_t>(loop.resistor)];
      std::string bonds;
      for (std::size_t i = 0; i < loop.bonds.size(); ++i)
        bonds += (i ? ", " : "") + g_.bonds[static_cast<std::size_t>(loop.bonds[i])].name;
      diags_.warning("algebraic-loop", r.name_range,
                     "algebraic loop: the causality of resistor '" + r.name + "' is not fixed by sources or storage")
          .note("its arbitrary choice fixed bonds " + bonds)
          .note("the equations contain an implicit algebraic equation through these bonds");
    }
  }

  const ir::Graph& g_;
  DiagnosticEngine& diags_;
  Causality c_;
  std::vector<int> assigned_, imposes_;
  std::vector<bool> settled_;
  std::vector<int> work_, trail_;
  int origin_ = -1;
  Phase phase_ = Phase::kSource;
};

}  // namespace

Causality assign_causality(const ir::Graph& graph, DiagnosticEngine& diags) {
  return Scap(graph, diags).run();
}

}  // namespace bondc
