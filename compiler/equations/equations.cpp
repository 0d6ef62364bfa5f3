#include "equations/equations.h"

#include <deque>
#include <functional>
#include <map>
#include <set>

#include "symbolic/lower.h"

namespace bondc::equations {
namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::realsymbol;
using ir::ElementKind;
using SymbolIndex = std::map<ex, int, GiNaC::ex_is_less>;

/// The largest block of resistor variables coupled through resistive loops
/// whose linear system the pH form solves symbolically (GiNaC's inverse is
/// cubic in it).
constexpr unsigned kMaxResistiveLoop = 64;

/// The most terms the gradient of one energy may have once expanded: a
/// dense energy of n components has n^2 (10^6 at n = 1000 took 44 s),
/// one that sums over them n.
constexpr std::size_t kMaxGradientTerms = 200000;

/// Options of subs() for maps whose keys are symbols: looked up per node,
/// and no scan of the map for products. Without them GiNaC walks the whole
/// map at every node, which is quadratic in a multibond's dimension.
constexpr unsigned kSymbols = GiNaC::subs_options::no_pattern | GiNaC::subs_options::pattern_is_not_product;

/// Whether the bond's half-arrow agrees with the element's natural power
/// direction on that port: into storage, resistors and two-port p1; out of
/// sources, top-level ports and two-port p2. Against it, the element's flow
/// is the bond's flow negated (its effort is the bond's effort either way).
int orientation(const ir::Graph& g, int element, int port) {
  const ir::Element& el = g.elements[std::size_t(element)];
  const ir::Bond& b = g.bonds[std::size_t(el.bonds[std::size_t(port)])];
  bool natural_in = el.kind == ElementKind::kC || el.kind == ElementKind::kI || el.kind == ElementKind::kR ||
                    (ir::is_two_port(el.kind) && port == 0);
  bool in = b.head == element;
  return in == natural_in ? 1 : -1;
}

matrix column(const std::vector<realsymbol>& v) {
  matrix m(static_cast<unsigned>(v.size()), 1);
  for (unsigned i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

std::vector<realsymbol> symbols(const std::string& base, int n) {
  std::vector<realsymbol> out;
  for (int k = 0; k < n; ++k) out.emplace_back(n == 1 ? base : base + "_" + std::to_string(k));
  return out;
}

void collect_symbols(const ex& e, GiNaC::exset& out) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it)) out.insert(*it);
}

bool depends_on_any(const ex& e, const SymbolIndex& set) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::symbol>(*it) && set.count(*it)) return true;
  return false;
}

/// A port of the junction structure in (1): what it feeds in (`in`) and
/// the bond expressions that come out (`out`), with its power sign.
struct StructurePort {
  std::string label;
  std::vector<realsymbol> in;
  std::vector<ex> out;  ///< bond expressions, resolved later
  int sign = -1;        ///< +1 for sources and ports, -1 for storage and resistors
};

class Deriver {
 public:
  Deriver(const ir::Graph& g, const Causality& c, const symbolic::Symbols& s, DiagnosticEngine& d)
      : g_(g), c_(c), s_(s), diags_(d) {}

  std::optional<Equations> run() {
    eq_.model = g_.model;
    make_bond_variables();
    bool ok = true;
    for (std::size_t i = 0; i < g_.elements.size(); ++i) ok = element(int(i)) && ok;
    if (!ok || !resolve_structure()) return std::nullopt;
    build_psi();
    close();
    if (failed_) return std::nullopt;
    ph_form();
    expand_all();
    build_program();
    return std::move(eq_);
  }

 private:
  /// Every stored expression in expanded form: a sum of products has one
  /// structure whatever GiNaC's (run-dependent) term order, so printed and
  /// generated forms are reproducible once operands are sorted.
  void expand_all() {
    auto all = [](std::vector<ex>& v) {
      for (ex& e : v) e = e.expand();
    };
    auto mat = [](symbolic::SparseMatrix& m) { m = m.expanded(); };
    for (StateVar& v : eq_.states) v.dH = v.dH.expand();
    eq_.H = eq_.H.expand();
    for (ExternalPort& p : eq_.ports) {
      all(p.value);
      all(p.y);
      p.power = p.power.expand();
    }
    for (ResistorPort& r : eq_.resistors) {
      all(r.e);
      all(r.f);
    }
    all(eq_.xdot);
    all(eq_.xdot_of_coenergy);
    all(eq_.residuals);
    eq_.dissipated_power = eq_.dissipated_power.expand();
    for (Tank& t : eq_.tanks) t.P_mod = t.P_mod.expand();
    for (RobotTerms& r : eq_.robots)
      for (auto* v : {&r.theta, &r.dtheta, &r.ddtheta, &r.applied_torque}) all(*v);
    for (ControllerTerms& c : eq_.controllers)
      for (auto& [name, values] : c.fields) all(values);
    mat(eq_.psi);
    if (eq_.ph)
      for (symbolic::SparseMatrix* m : {&eq_.ph->J, &eq_.ph->R, &eq_.ph->G, &eq_.ph->P, &eq_.ph->M, &eq_.ph->S}) mat(*m);
  }

  // --- bond variables and the causal assignments ------------------------

  void make_bond_variables() {
    for (const ir::Bond& b : g_.bonds) {
      int n = std::max(b.dim, 1);
      std::string name = symbolic::identifier(b.name);
      effort_.push_back(symbols("e_" + name, n));
      flow_.push_back(symbols("f_" + name, n));
      for (int k = 0; k < n; ++k) {
        unknown_.emplace(effort_.back()[std::size_t(k)], int(rhs_.size()));
        rhs_.push_back(ex());
        unknown_.emplace(flow_.back()[std::size_t(k)], int(rhs_.size()));
        rhs_.push_back(ex());
        bond_of_.insert(bond_of_.end(), 2, int(effort_.size()) - 1);
      }
    }
  }

  void assign(const realsymbol& var, const ex& value) { rhs_[std::size_t(unknown_.at(var))] = value; }
  void assign(const std::vector<realsymbol>& vars, const matrix& value) {
    for (unsigned k = 0; k < vars.size(); ++k) assign(vars[k], value(k, 0));
  }

  const std::vector<realsymbol>& e_of(int element, int port) const {
    return effort_[std::size_t(g_.elements[std::size_t(element)].bonds[std::size_t(port)])];
  }
  const std::vector<realsymbol>& f_of(int element, int port) const {
    return flow_[std::size_t(g_.elements[std::size_t(element)].bonds[std::size_t(port)])];
  }
  /// The element's own flow on `port` (natural orientation), as bond flows.
  matrix own_flow(int element, int port) const {
    return column(f_of(element, port)).mul_scalar(orientation(g_, element, port));
  }
  bool sets_effort(int element, int port) const {
    return c_.sets_effort(g_, g_.elements[std::size_t(element)].bonds[std::size_t(port)], element);
  }

  std::optional<matrix> lower(const ir::Expr& expr) {
    symbolic::LowerContext cx;
    cx.symbols = &s_;
    symbolic::Lowered l = symbolic::lower(expr, cx);
    if (!l.value) diags_.error("invalid-law", l.where, l.error);
    return l.value;
  }

  bool element(int i) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    if (el.bonds.empty() || el.bonds[0] < 0) return true;
    int n = std::max(el.dim, 1);
    switch (el.kind) {
      case ElementKind::kC:
      case ElementKind::kI: return storage(i, n);
      case ElementKind::kR: return resistor(i, n);
      case ElementKind::kSe:
      case ElementKind::kSf:
      case ElementKind::kPort: return external(i, n);
      case ElementKind::kTF:
      case ElementKind::kMTF:
      case ElementKind::kGY:
      case ElementKind::kMGY: return two_port(i, n);
      case ElementKind::kZero:
      case ElementKind::kOne: junction(i); return true;
    }
    return true;
  }

  RobotTerms& robot_terms(int robot) {
    for (RobotTerms& r : eq_.robots)
      if (r.robot == robot) return r;
    const ir::Robot& ir_robot = g_.robots[std::size_t(robot)];
    RobotTerms r;
    r.robot = robot;
    r.H = realsymbol("H_" + symbolic::identifier(ir_robot.name));
    bool reparametrised = false;
    for (const auto& c : ir_robot.joint_coordinate) reparametrised = reparametrised || c.has_value();
    for (std::size_t k = 0; reparametrised && k < ir_robot.joint_coordinate.size(); ++k) {
      const realsymbol q = s_.state(ir_robot.q_storage, int(k));
      ex theta = q;
      if (const auto& c = ir_robot.joint_coordinate[k]) {
        auto m = lower(*c);
        theta = m && symbolic::is_scalar(*m) ? symbolic::scalar(*m) : ex(q);
        if (m && !symbolic::is_scalar(*m)) diags_.error("invalid-law", c->range, "a joint coordinate must be a scalar");
      }
      r.theta.push_back(theta);
      r.dtheta.push_back(theta.diff(q));
      r.ddtheta.push_back(theta.diff(q, 2));
    }
    eq_.robots.push_back(r);
    return eq_.robots.back();
  }

  /// The energy of a storage element: its law, or for a robot's storage
  /// pair the robot's energy symbol (counted once, on p).
  std::optional<matrix> energy(int i) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    if (el.robot < 0) return lower(*el.law);
    RobotTerms& r = robot_terms(el.robot);
    int first = int(eq_.states.size());
    bool is_q = g_.robots[std::size_t(el.robot)].q_storage == i;
    (is_q ? r.q_state : r.p_state) = first;
    return matrix{{is_q ? ex(0) : ex(r.H)}};
  }

  bool storage(int i, int n) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    bool is_c = el.kind == ElementKind::kC;
    auto H = energy(i);
    if (!H) return false;
    if (!symbolic::is_scalar(*H)) {
      diags_.error("invalid-law", el.law_range, "the energy H of '" + el.name + "' must be a scalar");
      return false;
    }
    if (el.guard >= 0 && !guard_storage(i, *H)) return false;
    bool integral = sets_effort(i, 0) == is_c;  // C imposes effort, I imposes flow
    StructurePort port{el.name, {}, {}, -1};
    // dH/dx for all components at once: H's terms are differentiated by the
    // states they hold, not all of H by each of n states (O(n^2)).
    symbolic::SymbolColumns column_of;
    for (int k = 0; k < n; ++k) column_of.emplace(s_.state(i, k), unsigned(k));
    symbolic::SparseMatrix::Row gradient;
    if (el.robot < 0) {
      auto g = symbolic::sparse_gradient(symbolic::scalar(*H), column_of, kMaxGradientTerms);
      if (!g) {
        diags_.error("invalid-law", el.law_range,
                     "the energy of '" + el.name + "' couples its " + std::to_string(n) +
                         " components densely: its gradient has more than " + std::to_string(kMaxGradientTerms) +
                         " terms, which the equations cannot expand")
            .note("an energy that is a sum over the components (dot(x, x), sums of squares) has n terms");
        return false;
      }
      gradient = std::move(*g);
    }
    for (int k = 0; k < n; ++k) {
      StateVar v;
      v.x = s_.state(i, k);
      v.z = realsymbol("dH_" + GiNaC::ex_to<GiNaC::symbol>(v.x).get_name());
      v.xdot = realsymbol("der_" + GiNaC::ex_to<GiNaC::symbol>(v.x).get_name());
      // e = dH/dx (C), f = dH/dp (I); a robot's from its dynamics.
      auto dH = gradient.find(unsigned(k));
      v.dH = el.robot >= 0 ? ex(v.z) : dH == gradient.end() ? ex(0) : dH->second;
      v.element = i;
      v.component = k;
      v.unit = el.state->unit;
      if (el.robot >= 0 && !el.port_effort_units.empty()) {
        // Per joint: q in rad or m, p in N*m*s or N*s.
        const Unit& torque = el.port_effort_units[0][std::size_t(k)];
        v.unit = is_c ? Unit::joule() / torque : torque * Unit::second();
      }
      v.initial = std::size_t(k) < el.state->initial.size() ? el.state->initial[std::size_t(k)] : 0.0;
      v.independent = integral;
      // Integral: the port takes z and gives x'. Derivative: takes x' and gives
      // the variable that fixes the state through a constraint of (3).
      port.in.push_back(integral ? v.z : v.xdot);
      eq_.states.push_back(v);
    }
    eq_.H += symbolic::scalar(*H);
    int sigma = orientation(g_, i, 0);
    const auto& e = e_of(i, 0);
    const auto& f = f_of(i, 0);
    for (int k = 0; k < n; ++k) {
      const realsymbol& w = port.in[std::size_t(k)];
      // C: x' = own flow, e = dH/dx.  I: p' = e, own flow = dH/dp.
      if (is_c == integral) assign(e[std::size_t(k)], w);
      else assign(f[std::size_t(k)], sigma * w);
      port.out.push_back(is_c == integral ? ex(sigma * f[std::size_t(k)]) : ex(e[std::size_t(k)]));
    }
    if (integral) storage_ports_.push_back(port);
    else derivative_ports_.push_back(port);
    return true;
  }

  /// A guarded storage sees its tank's effective time instead of t.
  bool guard_storage(int i, GiNaC::matrix& H) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    Tank* tank = nullptr;
    for (Tank& t : eq_.tanks)
      if (t.guard == el.guard) tank = &t;
    if (!tank) {
      const ir::Guard& gd = g_.guards[std::size_t(el.guard)];
      Tank t;
      t.guard = el.guard;
      t.name = gd.name;
      std::string id = symbolic::identifier(gd.name);
      t.tau = realsymbol(id + "_tau");
      t.x = realsymbol(id + "_x");
      t.P_mod = 0;
      t.x0 = gd.x0;
      t.T_min = gd.T_min;
      t.T_max = gd.T_max;
      eq_.tanks.push_back(t);
      tank = &eq_.tanks.back();
    }
    H(0, 0) = H(0, 0).subs(s_.time() == tank->tau);
    tank->P_mod += H(0, 0).diff(tank->tau);
    tank->guarded.push_back(i);
    if (reads(*el.law, ir::Expr::Kind::kInput) && tank->unsupported.empty())
      tank->unsupported = "'" + el.name + "' is modulated by an input, whose rate the tank would need";
    return true;
  }

  bool resistor(int i, int n) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    ResistorPort r;
    r.element = i;
    r.sets_effort = sets_effort(i, 0);
    r.v = symbols("v_" + symbolic::identifier(el.name), n);
    int sigma = orientation(g_, i, 0);
    StructurePort port{el.name, r.v, {}, -1};
    for (int k = 0; k < n; ++k) {
      if (r.sets_effort) {
        assign(e_of(i, 0)[std::size_t(k)], r.v[std::size_t(k)]);
        port.out.push_back(sigma * f_of(i, 0)[std::size_t(k)]);
      } else {
        assign(f_of(i, 0)[std::size_t(k)], sigma * r.v[std::size_t(k)]);
        port.out.push_back(e_of(i, 0)[std::size_t(k)]);
      }
    }
    eq_.resistors.push_back(r);
    resistor_ports_.push_back(port);
    return true;
  }

  bool external(int i, int n) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    ExternalPort p;
    p.element = i;
    p.name = el.name;
    p.dim = n;
    p.effort_in = sets_effort(i, 0);
    const ir::Bond& b = g_.bonds[std::size_t(el.bonds[0])];
    if (b.effort_unit) p.effort_unit = *b.effort_unit;
    if (b.flow_unit) p.flow_unit = *b.flow_unit;
    p.u = symbols("u_" + symbolic::identifier(el.name), n);
    if (el.kind == ElementKind::kPort) {
      for (const realsymbol& u : p.u) p.value.push_back(u);
    } else if (el.controller != ir::ControllerKind::kNone) {
      const ControllerTerms* c = controller_terms(i, n);
      if (!c) return false;
      p.value.assign(c->effort.begin(), c->effort.end());
      p.controller = true;
    } else {
      auto law = lower(*el.law);
      if (!law) return false;
      // A source of exactly 0 (a wall, a short) is zero on every component.
      if (n > 1 && symbolic::is_scalar(*law) && (*law)(0, 0).is_zero()) law = matrix(unsigned(n), 1);
      if (law->rows() != unsigned(n) || law->cols() != 1) {
        diags_.error("invalid-law", el.law_range,
                     "the law of '" + el.name + "' has " + std::to_string(law->rows()) + "x" +
                         std::to_string(law->cols()) + " components, its bond " + std::to_string(n));
        return false;
      }
      for (int k = 0; k < n; ++k) p.value.push_back((*law)(unsigned(k), 0));
      p.state_modulated = reads(*el.law, ir::Expr::Kind::kState);
    }
    int sigma = orientation(g_, i, 0);
    StructurePort port{el.name, p.u, {}, +1};
    for (int k = 0; k < n; ++k) {
      if (p.effort_in) {
        assign(e_of(i, 0)[std::size_t(k)], p.u[std::size_t(k)]);
        port.out.push_back(sigma * f_of(i, 0)[std::size_t(k)]);
      } else {
        assign(f_of(i, 0)[std::size_t(k)], sigma * p.u[std::size_t(k)]);
        port.out.push_back(e_of(i, 0)[std::size_t(k)]);
      }
    }
    eq_.ports.push_back(p);
    external_ports_.push_back(port);
    return true;
  }

  /// The terms of controller element `i` (dimension n), made on first use:
  /// its effort symbols and energy, its fields lowered.
  const ControllerTerms* controller_terms(int i, int n) {
    for (const ControllerTerms& c : eq_.controllers)
      if (c.element == i) return &c;
    const ir::Element& el = g_.elements[std::size_t(i)];
    if (el.robot < 0) return nullptr;  // unbound, reported by elaboration
    ControllerTerms c;
    c.element = i;
    c.kind = el.controller;
    c.robot = el.robot;
    c.frame = el.controller_frame;
    std::string id = symbolic::identifier(el.name);
    const bool joint = el.controller == ir::ControllerKind::kJointSpring;
    const unsigned count = joint ? unsigned(n) : 3u;
    for (const auto& [name, expr] : el.controller_fields) {
      auto v = lower(expr);
      if (!v) return nullptr;
      if (!symbolic::is_scalar(*v) && v->rows() != count) return nullptr;  // reported by elaboration
      std::vector<ex> values;
      for (unsigned k = 0; k < count; ++k) values.push_back(symbolic::is_scalar(*v) ? (*v)(0, 0) : (*v)(k, 0));
      if (name == "position")
        for (const ex& x : values) c.moving = c.moving || x.has(s_.time());
      c.fields.emplace_back(name, std::move(values));
    }
    // The effort in the bond's orientation: the kernel's value points into a
    // spring (the wrench on it) and out of gravity compensation (the torque
    // it applies).
    const ir::Bond& b = g_.bonds[std::size_t(el.bonds[0])];
    bool spring = el.controller == ir::ControllerKind::kCartesianSpring;
    c.sign = (spring ? b.head == i : b.tail == i) ? 1 : -1;
    const bool damper = el.controller == ir::ControllerKind::kCartesianDamper;
    const bool projection = ir::is_controller_mtf(el.controller);
    if (el.controller == ir::ControllerKind::kNullspaceDamper) {
      c.B = symmetric_symbols("B_" + id, unsigned(n));
    } else if (damper || projection) {
      if (damper) {
        c.B = symmetric_symbols("B_" + id, 6);
      } else {
        c.N = matrix(unsigned(n), unsigned(n));
        for (unsigned r = 0; r < unsigned(n); ++r)
          for (unsigned col = 0; col < unsigned(n); ++col)
            c.N(r, col) = realsymbol("N_" + id + "_" + std::to_string(r) + "_" + std::to_string(col));
      }
      if (el.damped_spring < 0) return nullptr;  // reported by elaboration
      c.spring = terms_index(el.damped_spring);
      if (c.spring < 0) return nullptr;
      if (projection) c.frame = eq_.controllers[std::size_t(c.spring)].frame;  // the task's Jacobian
    } else {
      c.effort = symbols((spring ? "w_" : joint || el.controller == ir::ControllerKind::kEnergyBudget ? "tau_" : "g_") + id, n);
      c.energy = realsymbol("U_" + id);
    }
    if (el.shaped_under >= 0 && (c.shaped_under = terms_index(el.shaped_under)) < 0) return nullptr;
    c.guard = el.guard;
    if (joint && (!c.field("K") || !c.field("q_rest"))) return nullptr;  // reported by elaboration
    eq_.controllers.push_back(std::move(c));
    return &eq_.controllers.back();
  }

  /// The index in Equations::controllers of the terms of the spring
  /// `element` another element names. Springs are terms of their own bonds;
  /// one not met yet is made now (its terms are pushed last). -1 when they
  /// cannot be made.
  int terms_index(int element) {
    for (const ControllerTerms& other : eq_.controllers)
      if (other.element == element) return int(&other - eq_.controllers.data());
    const ir::Element& s = g_.elements[std::size_t(element)];
    if (!controller_terms(element, std::max(s.dim, 1))) return -1;
    return int(eq_.controllers.size()) - 1;
  }

  /// A d x d symmetric matrix of symbols: (i, j) and (j, i) are one.
  static matrix symmetric_symbols(const std::string& prefix, unsigned d) {
    matrix B(d, d);
    for (unsigned r = 0; r < d; ++r)
      for (unsigned col = r; col < d; ++col)
        B(r, col) = B(col, r) = realsymbol(prefix + "_" + std::to_string(r) + "_" + std::to_string(col));
    return B;
  }

  /// A CartesianDamper's or NullspaceDamper's law e = B f (B symmetric,
  /// from the kernel).
  std::optional<std::vector<ex>> damper_output(const ResistorPort& r, const std::vector<ex>& input) {
    const ControllerTerms* c = controller_terms(r.element, int(r.v.size()));
    if (!c) return std::nullopt;
    // Elaboration binds a Cartesian damper to a frame through 1-junctions
    // only, whose flow the frame imposes, and a nullspace damper to a joint
    // junction, whose flow the robot imposes: each receives the flow.
    if (!r.sets_effort) return std::nullopt;
    const unsigned d = c->B.rows();
    matrix f(d, 1);
    for (unsigned k = 0; k < d; ++k) f(k, 0) = input[k];
    matrix e = c->B.mul(f);
    std::vector<ex> out;
    for (unsigned k = 0; k < d; ++k) out.push_back(e(k, 0).expand());
    return out;
  }

  /// Whether `e` reads anything of `kind` (a state, an input).
  static bool reads(const ir::Expr& e, ir::Expr::Kind kind) {
    if (e.kind == kind) return true;
    for (const ir::Expr& a : e.args)
      if (reads(a, kind)) return true;
    return false;
  }

  /// A robot frame: f2 = J_b f1 (joint velocities to the body twist), e1 =
  /// J_b^T e2 (the wrench to joint torques), with J_b's entries as symbols.
  bool robot_frame(int i) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    if (!sets_effort(i, 0)) {
      diags_.error("frame-causality", el.range,
                   "the frame port '" + el.name + "' would impose the twist of its frame on the robot")
          .note("the body Jacobian maps joint velocities to the twist and cannot be inverted: bond the frame "
                "to an element that takes the twist and returns a wrench (a spring, a damper, a wrench source)");
      return false;
    }
    RobotTerms& r = robot_terms(el.robot);
    const auto n = unsigned(g_.bonds[std::size_t(el.bonds[0])].dim);  // the joints
    std::string id = "J_" + symbolic::identifier(el.name);
    RobotTerms::FrameJacobian fj{i, el.robot_frame, matrix(6, n)};
    for (unsigned row = 0; row < 6; ++row)
      for (unsigned col = 0; col < n; ++col)
        fj.J(row, col) = realsymbol(id + "_" + std::to_string(row) + "_" + std::to_string(col));
    assign(e_of(i, 0), fj.J.transpose().mul(column(e_of(i, 1))));
    assign(f_of(i, 1), fj.J.mul(own_flow(i, 0)).mul_scalar(orientation(g_, i, 1)));
    r.frames.push_back(fj);
    return true;
  }

  /// A NullspaceProjection: f2 = f1 (the joint velocities pass), e1 =
  /// N(q) e2 (the lower-priority torques are projected, eq. 3.16); a
  /// DynamicDecoupling: f2 = f1 (the frame's twist passes), e1 = Lambda(q)
  /// Lambda_d^-1 e2 (sec. 3.5). The modulus's entries are symbols.
  bool projection(int i, int n) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    if (!sets_effort(i, 0)) {
      const bool joint = el.controller == ir::ControllerKind::kNullspaceProjection;
      diags_.error("frame-causality", el.range,
                   "the " + std::string(joint ? "projection" : "decoupling") + " '" + el.name + "' would impose " +
                       (joint ? "joint velocities on the robot" : "a twist on its frame"))
          .note(std::string("a ") + ir::controller_kind_name(el.controller) + " passes the " +
                (joint ? "robot's joint velocities" : "frame's twist") +
                " from its first port to its second: bond only elements that take a flow (frames, springs, "
                "dampers) below it");
      return false;
    }
    const ControllerTerms* c = controller_terms(i, n);
    if (!c) return false;
    assign(e_of(i, 0), c->N.mul(column(e_of(i, 1))));
    assign(f_of(i, 1), own_flow(i, 0).mul_scalar(orientation(g_, i, 1)));
    return true;
  }

  bool two_port(int i, int n) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    if (el.bonds.size() < 2 || el.bonds[1] < 0) return true;
    if (!el.robot_frame.empty()) return robot_frame(i);
    if (ir::is_controller_mtf(el.controller)) return projection(i, n);
    auto r = lower(*el.law);
    if (!r) return false;
    const matrix& rm = *r;
    // A scalar modulus relates the components one by one (r I): applied as
    // a scalar, not expanded into an n x n matrix (whose inverse is cubic in n).
    bool scalar = symbolic::is_scalar(rm);
    if (!scalar && (rm.rows() != unsigned(n) || rm.cols() != unsigned(n))) {
      diags_.error("invalid-law", el.law_range,
                   "the modulus of '" + el.name + "' must be a scalar or a " + std::to_string(n) + "x" +
                       std::to_string(n) + " matrix");
      return false;
    }
    auto times = [&](const matrix& m, const matrix& v) { return scalar ? v.mul_scalar(m(0, 0)) : m.mul(v); };
    matrix e1 = column(e_of(i, 0)), e2 = column(e_of(i, 1));
    matrix f1 = own_flow(i, 0), f2 = own_flow(i, 1);
    int s1 = orientation(g_, i, 0), s2 = orientation(g_, i, 1);
    bool gyrator = ir::is_gyrator(el.kind);
    bool effort1 = sets_effort(i, 0);
    auto inverse = [&](const matrix& m) -> std::optional<matrix> {
      try {
        return m.inverse();
      } catch (const std::exception&) {
        diags_.error("singular-modulus", el.law_range,
                     "the modulus of '" + el.name + "' is singular, but the causality needs its inverse");
        return std::nullopt;
      }
    };
    if (!gyrator) {
      // TF: f2 = r f1, e1 = r^T e2 (power conserving).
      if (effort1) {
        assign(e_of(i, 0), times(rm.transpose(), e2));
        assign(f_of(i, 1), times(rm, f1).mul_scalar(s2));
      } else {
        auto ri = inverse(rm);
        if (!ri) return false;
        assign(e_of(i, 1), times(ri->transpose(), e1));
        assign(f_of(i, 0), times(*ri, f2).mul_scalar(s1));
      }
    } else {
      // GY: e2 = r f1, e1 = r^T f2.
      if (effort1) {
        assign(e_of(i, 0), times(rm.transpose(), f2));
        assign(e_of(i, 1), times(rm, f1));
      } else {
        auto ri = inverse(rm);
        if (!ri) return false;
        assign(f_of(i, 1), times(ri->transpose(), e1).mul_scalar(s2));
        assign(f_of(i, 0), times(*ri, e2).mul_scalar(s1));
      }
    }
    return true;
  }

  void junction(int i) {
    const ir::Element& el = g_.elements[std::size_t(i)];
    bool zero = el.kind == ElementKind::kZero;
    // The strong bond: on a 0-junction the one that imposes the effort, on a
    // 1-junction the one that imposes the flow (the junction sets its effort).
    int strong = -1;
    for (int b : el.bonds)
      if (b >= 0 && c_.sets_effort(g_, b, i) != zero) strong = b;
    if (strong < 0) return;  // a conflict, reported by causality
    int n = std::max(el.dim, 1);
    auto sign = [&](int b) { return g_.bonds[std::size_t(b)].head == i ? 1 : -1; };
    for (int k = 0; k < n; ++k) {
      auto& common = zero ? effort_ : flow_;
      auto& summed = zero ? flow_ : effort_;
      ex sum = 0;
      for (int b : el.bonds) {
        if (b < 0 || b == strong) continue;
        assign(common[std::size_t(b)][std::size_t(k)], common[std::size_t(strong)][std::size_t(k)]);
        sum += sign(b) * summed[std::size_t(b)][std::size_t(k)];
      }
      assign(summed[std::size_t(strong)][std::size_t(k)], -sign(strong) * sum);
    }
  }

  // --- resolution in causal order ---------------------------------------

  bool resolve_structure() {
    std::size_t n = rhs_.size();
    std::vector<std::vector<int>> users(n);
    std::vector<int> pending(n, 0);
    for (std::size_t v = 0; v < n; ++v) {
      GiNaC::exset deps;
      collect_symbols(rhs_[v], deps);
      for (const ex& d : deps) {
        auto it = unknown_.find(d);
        if (it == unknown_.end()) continue;
        users[std::size_t(it->second)].push_back(int(v));
        ++pending[v];
      }
    }
    std::deque<int> ready;
    for (std::size_t v = 0; v < n; ++v)
      if (pending[v] == 0) ready.push_back(int(v));
    std::size_t done = 0;
    while (!ready.empty()) {
      int v = ready.front();
      ready.pop_front();
      ++done;
      GiNaC::exmap known;
      GiNaC::exset deps;
      collect_symbols(rhs_[std::size_t(v)], deps);
      for (const ex& d : deps)
        if (auto it = unknown_.find(d); it != unknown_.end()) known[d] = resolved_[it->second];
      resolved_[v] = rhs_[std::size_t(v)].subs(known, kSymbols).expand();
      for (int u : users[std::size_t(v)])
        if (--pending[std::size_t(u)] == 0) ready.push_back(u);
    }
    if (done == n) return true;
    for (std::size_t v = 0; v < n; ++v)
      if (pending[v] > 0) {
        const ir::Bond& b = g_.bonds[std::size_t(bond_of_[v])];
        diags_.error("singular-junction-structure", b.range,
                     "bond '" + b.name + "' is on a loop of junctions and two-ports that no element closes: "
                     "its " + (v % 2 == 0 ? "effort" : "flow") + " is not determined")
            .note("a loop of bonds between junctions needs a storage or resistor on it, or one bond less");
        return false;
      }
    return false;
  }

  ex structure(const ex& bond_expr) const {
    GiNaC::exmap m;
    GiNaC::exset deps;
    collect_symbols(bond_expr, deps);
    for (const ex& d : deps)
      if (auto it = unknown_.find(d); it != unknown_.end()) m[d] = resolved_.at(it->second);
    return bond_expr.subs(m, kSymbols).expand();
  }

  std::vector<const StructurePort*> all_ports() const {
    std::vector<const StructurePort*> out;
    for (const auto* group : {&storage_ports_, &derivative_ports_, &resistor_ports_, &external_ports_})
      for (const StructurePort& p : *group) out.push_back(&p);
    return out;
  }

  void build_psi() {
    auto ports = all_ports();
    symbolic::SymbolColumns column_of;
    std::vector<std::pair<ex, int>> out;
    for (const StructurePort* p : ports) {
      for (std::size_t k = 0; k < p->in.size(); ++k) {
        column_of.emplace(p->in[k], unsigned(out.size()));
        out.emplace_back(structure(p->out[k]), p->sign);
        eq_.psi_labels.push_back(p->label + (p->in.size() > 1 ? "[" + std::to_string(k) + "]" : ""));
      }
    }
    auto n = static_cast<unsigned>(out.size());
    symbolic::SparseMatrix psi(n, n);
    for (unsigned r = 0; r < n; ++r)
      for (const auto& [c, d] : symbolic::sparse_gradient(out[r].first, column_of))
        psi.set(r, c, (out[r].second * d).expand());
    eq_.psi = psi;
  }

  // --- closing the ports: explicit equations or the DAE -----------------

  /// The law of resistor `r` applied to its input: its output values, or
  /// nullopt when the law has to be solved for the output and is not
  /// linear in it.
  std::optional<std::vector<ex>> resistor_output(const ResistorPort& r, const std::vector<ex>& input) {
    const ir::Element& el = g_.elements[std::size_t(r.element)];
    int n = int(r.v.size());
    if (el.controller == ir::ControllerKind::kCartesianDamper || el.controller == ir::ControllerKind::kNullspaceDamper)
      return damper_output(r, input);
    bool law_gives_effort = el.law_kind == ir::LawKind::kEffort;
    // The law in its own port symbols, then the input substituted.
    std::vector<realsymbol> pe = symbols("pe", n), pf = symbols("pf", n);
    symbolic::LowerContext cx;
    cx.symbols = &s_;
    cx.port = [&](int, bool effort) { return column(effort ? pe : pf); };
    symbolic::Lowered law = symbolic::lower(*el.law, cx);
    if (!law.value || law.value->rows() != unsigned(n) || law.value->cols() != 1) {
      diags_.error("invalid-law", el.law_range,
                   law.value ? "the law of '" + el.name + "' must have " + std::to_string(n) + " components"
                             : law.error);
      failed_ = true;
      return std::nullopt;
    }
    // The resistor receives the flow when it sets the effort.
    const std::vector<realsymbol>& own_in = r.sets_effort ? pf : pe;
    const std::vector<realsymbol>& own_out = r.sets_effort ? pe : pf;
    GiNaC::exmap bind;
    for (int k = 0; k < n; ++k) bind[own_in[std::size_t(k)]] = input[std::size_t(k)];
    std::vector<ex> out;
    if (law_gives_effort == r.sets_effort) {
      for (int k = 0; k < n; ++k) out.push_back((*law.value)(unsigned(k), 0).subs(bind, kSymbols));
      return out;
    }
    // Invert: solve law(out) = in for out, which must enter linearly; block
    // by block of the components that the law couples (one per component
    // for a component-wise law), since lsolve is cubic in its unknowns.
    SymbolIndex unknown_out;
    symbolic::SymbolColumns column_of;
    for (int k = 0; k < n; ++k) {
      unknown_out.emplace(own_out[std::size_t(k)], k);
      column_of.emplace(own_out[std::size_t(k)], unsigned(k));
    }
    symbolic::SparseMatrix coupling{static_cast<unsigned>(n), static_cast<unsigned>(n)};
    std::vector<ex> laws;
    for (int k = 0; k < n; ++k) {
      laws.push_back((*law.value)(unsigned(k), 0).expand());
      coupling.set(unsigned(k), unsigned(k), 1);
      GiNaC::exset occurring;
      collect_symbols(laws.back(), occurring);
      for (const ex& v : occurring)
        if (auto it = column_of.find(v); it != column_of.end()) {
          if (laws.back().degree(v) > 1) return std::nullopt;
          coupling.set(unsigned(k), it->second, 1);
        }
    }
    out.resize(std::size_t(n));
    for (const std::vector<unsigned>& block : symbolic::coupled_blocks(coupling)) {
      if (block.size() > kMaxResistiveLoop) return std::nullopt;
      GiNaC::lst eqs, unknowns;
      for (unsigned k : block) {
        eqs.append(laws[k] == own_in[k]);
        unknowns.append(own_out[k]);
      }
      ex sol;
      try {
        sol = GiNaC::lsolve(eqs, unknowns);
      } catch (const std::exception&) {
        return std::nullopt;
      }
      if (sol.nops() != block.size()) return std::nullopt;
      for (std::size_t j = 0; j < block.size(); ++j) {
        ex value = sol.op(j).rhs().subs(bind, kSymbols);
        if (depends_on_any(value, unknown_out)) return std::nullopt;
        out[block[j]] = value.expand();
      }
    }
    return out;
  }

  void close() {
    GiNaC::exmap closing;  // z -> dH/dx, u -> source law, v -> resistor law
    for (const StateVar& v : eq_.states)
      if (v.independent) closing[v.z] = v.dH;
    for (const ExternalPort& p : eq_.ports)
      for (std::size_t k = 0; k < p.u.size(); ++k) closing[p.u[k]] = p.value[k];

    // Resistors close in dependency order: one whose input (through the
    // structure) needs another resistor's output waits for it. SCAP's loop
    // resistors, and any still on a cycle, are torn.
    std::vector<bool> torn(eq_.resistors.size(), false), closed(eq_.resistors.size(), false);
    for (const Causality::AlgebraicLoop& loop : c_.algebraic_loops)
      for (std::size_t r = 0; r < eq_.resistors.size(); ++r)
        if (eq_.resistors[r].element == loop.resistor) torn[r] = true;
    SymbolIndex open_v;
    for (std::size_t r = 0; r < eq_.resistors.size(); ++r)
      if (!torn[r])
        for (const realsymbol& v : eq_.resistors[r].v) open_v.emplace(v, int(r));
    std::vector<std::vector<ex>> inputs(eq_.resistors.size());
    for (std::size_t r = 0; r < eq_.resistors.size(); ++r)
      for (const ex& o : resistor_ports_[r].out) inputs[r].push_back(structure(o));

    std::vector<std::size_t> close_order;
    std::size_t remaining = eq_.resistors.size();
    while (remaining > 0) {
      bool progress = false;
      for (std::size_t r = 0; r < eq_.resistors.size(); ++r) {
        if (closed[r]) continue;
        bool waits = false;
        if (!torn[r])
          for (const ex& in : inputs[r])
            for (auto it = in.preorder_begin(); it != in.preorder_end(); ++it)
              if (auto f = open_v.find(*it); f != open_v.end() && std::size_t(f->second) != r) waits = true;
        if (waits) continue;
        close_resistor(r, inputs[r], torn[r], closing, open_v);
        close_order.push_back(r);
        closed[r] = true;
        --remaining;
        progress = true;
      }
      if (!progress) {
        // A cycle of resistors SCAP did not name: tear the first open one.
        for (std::size_t r = 0; r < eq_.resistors.size(); ++r)
          if (!closed[r]) {
            torn[r] = true;
            break;
          }
      }
    }

    // States in order: independent ones from the storage ports, dependent ones
    // get their derivative unknown.
    if (!eq_.is_dae() && !failed_) coenergy_form(close_order, inputs);
    std::size_t next_integral = 0;
    std::vector<ex> integral_rhs;
    for (const StructurePort& p : storage_ports_)
      for (const ex& o : p.out) integral_rhs.push_back(final_value(o, closing));
    for (const StateVar& v : eq_.states) eq_.xdot.push_back(v.independent ? integral_rhs[next_integral++] : ex(v.xdot));

    // Constraints of the dependent states: dH/dx_d = what the graph imposes.
    std::size_t d = 0;
    for (const StateVar& v : eq_.states) {
      if (v.independent) continue;
      const StructurePort& p = derivative_ports_[d];
      std::size_t k = std::size_t(v.component);
      eq_.residuals.push_back((v.dH - final_value(p.out[k], closing)).expand());
      eq_.residual_reasons.push_back("'" + g_.elements[std::size_t(v.element)].name +
                                     "' is in derivative causality: its state follows the others");
      if (k + 1 == p.out.size()) ++d;
    }

    for (ExternalPort& p : eq_.ports) {
      const StructurePort& sp = external_ports_[std::size_t(&p - eq_.ports.data())];
      GiNaC::exvector power;
      for (std::size_t k = 0; k < sp.out.size(); ++k) {
        p.y.push_back(final_value(sp.out[k], closing));
        power.push_back(p.value[k] * p.y.back());
      }
      p.power = symbolic::sum(power).expand();
    }
    GiNaC::exvector dissipated;
    for (ResistorPort& r : eq_.resistors) {
      const StructurePort& sp = resistor_ports_[std::size_t(&r - eq_.resistors.data())];
      for (std::size_t k = 0; k < r.v.size(); ++k) {
        ex in = final_value(sp.out[k], closing);
        ex out = final_value(r.v[k], closing);
        r.e.push_back(r.sets_effort ? out : in);
        r.f.push_back(r.sets_effort ? in : out);
        dissipated.push_back(r.e.back() * r.f.back());
      }
    }
    eq_.dissipated_power = symbolic::sum(dissipated).expand();
    for (RobotTerms& r : eq_.robots) applied_torque(r);
  }

  /// RobotTerms::applied_torque: at the 1-junction on q', a bond pointing
  /// into the junction brings power e^T q' to the robot.
  void applied_torque(RobotTerms& r) {
    const ir::Robot& robot = g_.robots[std::size_t(r.robot)];
    const ir::Element& junction = g_.elements[std::size_t(robot.junction)];
    const auto n = std::size_t(std::max(junction.dim, 1));
    r.applied_torque.assign(n, ex(0));
    for (int b : junction.bonds) {
      if (b < 0) continue;
      int other = g_.other_end(b, robot.junction);
      if (other == robot.q_storage || other == robot.p_storage || other == robot.damper) continue;
      int sign = g_.bonds[std::size_t(b)].head == robot.junction ? 1 : -1;
      for (std::size_t k = 0; k < n; ++k) r.applied_torque[k] += sign * effort_[std::size_t(b)][k];
    }
  }

  /// Equations::program: every assigned bond variable, resistor output and
  /// source value, ordered so that each follows what it reads.
  void build_program() {
    // Keyed by name: GiNaC orders symbols by a hash that changes between
    // runs, and the program's order must not.
    std::map<std::string, std::pair<realsymbol, ex>> rule;
    auto add = [&](const realsymbol& target, const ex& value) {
      rule.emplace(target.get_name(), std::pair{target, value});
    };
    for (const auto& [var, id] : unknown_) add(GiNaC::ex_to<realsymbol>(var), rhs_[std::size_t(id)]);
    for (std::size_t r = 0; r < eq_.resistors.size(); ++r) {
      if (eq_.resistors[r].torn) continue;
      auto out = resistor_output(eq_.resistors[r], resistor_ports_[r].out);
      if (!out) continue;
      for (std::size_t k = 0; k < out->size(); ++k) add(eq_.resistors[r].v[k], (*out)[k]);
    }
    for (const ExternalPort& p : eq_.ports)
      for (std::size_t k = 0; k < p.u.size(); ++k) add(p.u[k], p.value[k]);
    // Depth-first from the bonds in declaration order, dependencies by name.
    std::set<std::string> done;
    std::function<void(const std::string&)> emit = [&](const std::string& target) {
      auto it = rule.find(target);
      if (it == rule.end() || !done.insert(target).second) return;
      GiNaC::exset deps;
      collect_symbols(it->second.second, deps);
      std::set<std::string> names;
      for (const ex& d : deps) names.insert(GiNaC::ex_to<GiNaC::symbol>(d).get_name());
      for (const std::string& d : names) emit(d);
      eq_.program.push_back({it->second.first, it->second.second});
    };
    for (std::size_t b = 0; b < effort_.size(); ++b)
      for (std::size_t k = 0; k < effort_[b].size(); ++k) {
        emit(effort_[b][k].get_name());
        emit(flow_[b][k].get_name());
      }
  }

  /// x' with the co-energies z kept as symbols (explicit models): the
  /// closing again, in the order found, without z -> dH/dx.
  void coenergy_form(const std::vector<std::size_t>& order, const std::vector<std::vector<ex>>& inputs) {
    GiNaC::exmap closing;
    for (const ExternalPort& p : eq_.ports)
      for (std::size_t k = 0; k < p.u.size(); ++k) closing[p.u[k]] = p.value[k];
    for (std::size_t r : order) {
      std::vector<ex> in;
      for (const ex& i : inputs[r]) in.push_back(i.subs(closing, kSymbols).expand());
      auto out = resistor_output(eq_.resistors[r], in);
      if (!out) return;
      for (std::size_t k = 0; k < eq_.resistors[r].v.size(); ++k) closing[eq_.resistors[r].v[k]] = (*out)[k];
    }
    for (const StructurePort& p : storage_ports_)
      for (const ex& o : p.out) eq_.xdot_of_coenergy.push_back(structure(o).subs(closing, kSymbols).expand());
  }

  void close_resistor(std::size_t r, const std::vector<ex>& input, bool tear, GiNaC::exmap& closing,
                      SymbolIndex& open_v) {
    ResistorPort& rp = eq_.resistors[r];
    // An input that depends on the resistor's own output is a loop too.
    SymbolIndex own;
    for (const realsymbol& v : rp.v) own.emplace(v, 0);
    for (const ex& i : input)
      if (depends_on_any(i, own)) tear = true;
    std::vector<ex> in;
    for (const ex& i : input) in.push_back(i.subs(closing, kSymbols).expand());
    if (!tear) {
      if (auto out = resistor_output(rp, in)) {
        for (std::size_t k = 0; k < rp.v.size(); ++k) {
          closing[rp.v[k]] = (*out)[k];
          open_v.erase(rp.v[k]);
        }
        resubstitute(rp, closing);
        return;
      }
      if (failed_) return;
    }
    // Torn: the output is an unknown of (3), the law a residual.
    rp.torn = true;
    const ir::Element& el = g_.elements[std::size_t(rp.element)];
    std::vector<ex> v_as_ex(rp.v.begin(), rp.v.end());
    bool law_gives_output = (el.law_kind == ir::LawKind::kEffort) == rp.sets_effort;
    ResistorPort swapped = rp;
    swapped.sets_effort = !rp.sets_effort;
    // law(input) - output, or law(output) - input when written the other way.
    auto law = law_gives_output ? resistor_output(rp, in) : resistor_output(swapped, v_as_ex);
    if (!law) return;
    for (std::size_t k = 0; k < rp.v.size(); ++k) {
      eq_.w.push_back(rp.v[k]);
      open_v.erase(rp.v[k]);
      ex residual = law_gives_output ? ex(rp.v[k]) - (*law)[k] : in[k] - (*law)[k];
      eq_.residuals.push_back(residual);
      eq_.residual_reasons.push_back(
          (tear ? "'" + el.name + "' closes an algebraic loop"
                : "the law of '" + el.name + "' cannot be inverted symbolically for the causality it gets") +
          ": its " + (rp.sets_effort ? "effort" : "flow") + " is an algebraic unknown");
    }
  }

  void resubstitute(const ResistorPort& rp, GiNaC::exmap& closing) {
    GiNaC::exmap m;
    for (const realsymbol& v : rp.v) m[v] = closing[v];
    for (auto& [sym, value] : closing) value = value.subs(m, kSymbols);
    for (ex& r : eq_.residuals) r = r.subs(m, kSymbols);
  }

  ex final_value(const ex& bond_expr, const GiNaC::exmap& closing) const {
    return structure(bond_expr).subs(closing, kSymbols).expand();
  }

  void ph_form() {
    if (!derivative_ports_.empty()) {
      eq_.ph_missing_reason = "storage in derivative causality";
      return;
    }
    // A projection or a decoupling makes the junction structure create power:
    // splitting its relation into J = -J^T and R = R^T would describe no
    // Dirac structure (and expanding their moduli times the robot's
    // Jacobians took a three-task controller 40 s).
    for (const ControllerTerms& c : eq_.controllers)
      if (ir::is_controller_mtf(c.kind)) {
        eq_.ph_missing_reason = "the junction structure is not power continuous (" +
                                std::string(ir::controller_kind_name(c.kind)) + " '" +
                                g_.elements[std::size_t(c.element)].name + "')";
        return;
      }
    // Linear resistors v = K r_in (K independent of port variables).
    std::size_t nz = 0, nv = 0, nu = 0;
    for (const auto& p : storage_ports_) nz += p.in.size();
    for (const auto& p : resistor_ports_) nv += p.in.size();
    for (const auto& p : external_ports_) nu += p.in.size();
    symbolic::SparseMatrix K(static_cast<unsigned>(nv), static_cast<unsigned>(nv));
    std::size_t row = 0;
    for (std::size_t r = 0; r < eq_.resistors.size(); ++r) {
      std::size_t n = eq_.resistors[r].v.size();
      std::vector<realsymbol> probe = symbols("probe", int(n));
      std::vector<ex> probe_ex(probe.begin(), probe.end());
      ResistorPort rp = eq_.resistors[r];
      rp.torn = false;
      auto out = resistor_output(rp, probe_ex);
      if (!out) {
        eq_.ph_missing_reason = "the law of '" + g_.elements[std::size_t(rp.element)].name + "' is not linear";
        return;
      }
      SymbolIndex probes;
      symbolic::SymbolColumns column_of;
      GiNaC::exmap at_origin;
      for (std::size_t j = 0; j < n; ++j) {
        probes.emplace(probe[j], 0);
        column_of.emplace(probe[j], unsigned(row + j));
        at_origin[probe[j]] = 0;
      }
      for (std::size_t k = 0; k < n; ++k) {
        ex o = (*out)[k].expand();
        // A polynomial of degree 1: sign(f) differentiates to 0 but is not
        // linear. Only the probes that occur in o can make it non-polynomial.
        GiNaC::exset occurring;
        collect_symbols(o, occurring);
        GiNaC::lst vars;
        for (const ex& v : occurring)
          if (probes.count(v)) vars.append(v);
        bool linear = o.is_polynomial(vars) && o.subs(at_origin, kSymbols).is_zero();
        symbolic::SparseMatrix::Row gradient = symbolic::sparse_gradient(o, column_of);
        for (const auto& [c, kj] : gradient) linear = linear && !depends_on_any(kj, probes);
        if (!linear) {
          eq_.ph_missing_reason =
              "the law of '" + g_.elements[std::size_t(rp.element)].name + "' is not linear through the origin";
          return;
        }
        for (const auto& [c, kj] : gradient) K.set(unsigned(row + k), c, kj);
      }
      row += n;
    }
    // Phi blocks (without the power signs of psi): outputs x', r_in, y.
    auto block = [&](const std::vector<StructurePort>& outs, const std::vector<StructurePort>& ins) {
      std::size_t rows = 0, cols = 0;
      symbolic::SymbolColumns column_of;
      for (const auto& p : outs) rows += p.out.size();
      for (const auto& p : ins)
        for (const realsymbol& in : p.in) column_of.emplace(in, unsigned(cols++));
      symbolic::SparseMatrix m(static_cast<unsigned>(rows), static_cast<unsigned>(cols));
      unsigned r = 0;
      for (const auto& po : outs)
        for (const ex& o : po.out) {
          for (const auto& [c, d] : symbolic::sparse_gradient(structure(o), column_of)) m.set(r, c, d);
          ++r;
        }
      return m;
    };
    using symbolic::SparseMatrix;
    SparseMatrix Axz = block(storage_ports_, storage_ports_), Axv = block(storage_ports_, resistor_ports_),
                 Axu = block(storage_ports_, external_ports_);
    SparseMatrix Avz = block(resistor_ports_, storage_ports_), Avv = block(resistor_ports_, resistor_ports_),
                 Avu = block(resistor_ports_, external_ports_);
    SparseMatrix Ayz = block(external_ports_, storage_ports_), Ayv = block(external_ports_, resistor_ports_),
                 Ayu = block(external_ports_, external_ports_);
    SparseMatrix Q(static_cast<unsigned>(nv), static_cast<unsigned>(nz));
    SparseMatrix T(static_cast<unsigned>(nv), static_cast<unsigned>(nu));
    if (nv > 0) {
      // v = K (Avz z + Avv v + Avu u)  =>  (I - K Avv) v = K Avz z + K Avu u,
      // inverted block by block: resistors that no loop couples are
      // independent 1x1 blocks, however many components they have.
      SparseMatrix lhs = SparseMatrix::identity(static_cast<unsigned>(nv)).sub(K.mul(Avv)).expanded();
      std::string why;
      auto inv = symbolic::inverse(lhs, kMaxResistiveLoop, why);
      if (!inv) {
        eq_.ph_missing_reason = "the resistive loop cannot be solved: " + why;
        return;
      }
      SparseMatrix invK = inv->mul(K);
      Q = invK.mul(Avz);
      T = invK.mul(Avu);
    }
    SparseMatrix A = nv ? Axz.add(Axv.mul(Q)) : Axz, B = nv ? Axu.add(Axv.mul(T)) : Axu;
    SparseMatrix C = nv ? Ayz.add(Ayv.mul(Q)) : Ayz, D = nv ? Ayu.add(Ayv.mul(T)) : Ayu;
    const GiNaC::numeric half(1, 2);
    PhForm ph;
    ph.J = A.sub(A.transpose()).scaled(half).expanded();
    ph.R = A.add(A.transpose()).scaled(-half).expanded();
    ph.G = B.add(C.transpose()).scaled(half).expanded();
    ph.P = C.transpose().sub(B).scaled(half).expanded();
    ph.M = D.sub(D.transpose()).scaled(half).expanded();
    ph.S = D.add(D.transpose()).scaled(half).expanded();
    eq_.ph = ph;
  }

  const ir::Graph& g_;
  const Causality& c_;
  const symbolic::Symbols& s_;
  DiagnosticEngine& diags_;
  Equations eq_;
  bool failed_ = false;

  std::vector<std::vector<realsymbol>> effort_, flow_;  // per bond, per component
  SymbolIndex unknown_;                                 // bond variable -> id
  std::vector<ex> rhs_;                                 // id -> assigned expression
  std::vector<int> bond_of_;                            // id -> bond
  std::map<int, ex> resolved_;                          // id -> in [z; x_d'; v; u]
  std::vector<StructurePort> storage_ports_, derivative_ports_, resistor_ports_, external_ports_;
};

}  // namespace

std::optional<Equations> derive_equations(const ir::Graph& graph, const Causality& causality,
                                          const symbolic::Symbols& symbols, DiagnosticEngine& diags) {
  try {
    return Deriver(graph, causality, symbols, diags).run();
  } catch (const std::exception& e) {
    // GiNaC reports what it cannot evaluate (a pole, an overflow) by throwing.
    diags.error("invalid-law", {}, "the equations of '" + graph.model + "' cannot be derived: " + e.what());
    return std::nullopt;
  }
}

}  // namespace bondc::equations
