// Storage: its energy must not be modulated from outside its port (or the
// modulation must be paid from an energy tank), and it must be bounded below.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "bondc/robot/robot_model.h"
#include "passivity/checks.h"
#include "passivity/psd.h"

namespace bondc::passivity {
namespace {

std::string signal_name(const Context& cx, const Modulation& m) {
  switch (m.kind) {
    case Modulation::Signal::kInput: return "the input '" + cx.graph.inputs[std::size_t(m.index)].name + "'";
    case Modulation::Signal::kTime: return "the time 't'";
    case Modulation::Signal::kState: {
      int owner = cx.symbols.state_element(m.index);
      return "the state of '" + cx.graph.elements[std::size_t(owner)].name + "'";
    }
  }
  return "a signal";
}

/// H = 1/2 x^T Q x + b^T x + c with Q, b, c free of x. Q is sparse: the
/// gradient of H by x_r is taken from the terms that hold x_r, and its
/// derivatives by the states those terms hold, so that an energy with n
/// separate terms costs O(n), not O(n^2) differentiations of all of H.
struct Quadratic {
  symbolic::SparseMatrix Q;
  std::vector<GiNaC::ex> b;
  GiNaC::ex c;
};

std::optional<Quadratic> as_quadratic(const GiNaC::ex& H, const std::vector<GiNaC::realsymbol>& x) {
  auto small = expanded_if_small(H);
  if (!small) return std::nullopt;
  const GiNaC::ex& expanded = *small;
  auto n = static_cast<unsigned>(x.size());
  symbolic::SymbolColumns index;
  GiNaC::exmap origin;
  for (unsigned k = 0; k < n; ++k) {
    index.emplace(x[k], k);
    origin[x[k]] = 0;
  }
  // The terms of H by the states they hold.
  std::vector<GiNaC::ex> terms;
  if (GiNaC::is_a<GiNaC::add>(expanded))
    for (std::size_t k = 0; k < expanded.nops(); ++k) terms.push_back(expanded.op(k));
  else
    terms.push_back(expanded);
  std::vector<GiNaC::ex> gradient(n, 0);
  GiNaC::ex c = 0;
  for (const GiNaC::ex& term : terms) {
    symbolic::SparseMatrix::Row holds = symbolic::sparse_gradient(term, index);
    if (holds.empty()) {
      // sign(x) differentiates to 0 but is no constant.
      if (symbolic::holds_any(term, index)) return std::nullopt;
      c += term;
    }
    for (const auto& [r, d] : holds) gradient[r] += d;
  }
  Quadratic q{symbolic::SparseMatrix(n, n), {}, c};
  for (unsigned r = 0; r < n; ++r) {
    GiNaC::lst vars;
    symbolic::SparseMatrix::Row row = symbolic::sparse_gradient(gradient[r], index);
    for (const auto& [k, d] : row) vars.append(x[k]);
    // dH/dx_r must be affine in x: a polynomial whose second derivatives are free of x.
    if (!gradient[r].is_polynomial(vars)) return std::nullopt;
    q.b.push_back(gradient[r].subs(origin, GiNaC::subs_options::no_pattern).normal());
    for (const auto& [k, d] : row) {
      GiNaC::ex entry = d.normal();
      if (symbolic::holds_any(entry, index)) return std::nullopt;
      q.Q.set(r, k, entry);
    }
  }
  return q;
}

// The constant part of a quadratic: finite for each value of the
// parameters, or bounded below over the signals it depends on.
bool constant_bounded(const Context& cx, const GiNaC::ex& c) {
  Bound b = bound(c, cx.domain);
  return b.defined && (cx.domain.depends_on_parameters_only(c) || b.range.lo > -std::numeric_limits<double>::infinity());
}

/// Returns the check's detail when H is shown bounded below, else reports
/// the obstacle and returns nullopt.
std::optional<std::string> bounded_below(const Context& cx, int element, const GiNaC::ex& H, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(element)];
  Bound b = best_bound(H, cx.domain);
  if (b.defined && b.range.lo > -std::numeric_limits<double>::infinity())
    return "bounded below: H >= " + text(b.range.lo);
  int n = std::max(el.dim, 1);
  std::vector<GiNaC::realsymbol> x;  // copies of a realsymbol are the same symbol; a GiNaC::symbol slice is not
  for (int k = 0; k < n; ++k) x.push_back(cx.symbols.state(element, k));
  if (n == 1 && proves_even_polynomial_bounded_below(H, x[0], cx.domain))
    return "bounded below: even polynomial with a positive leading coefficient";

  std::string limit;  // why the Hessian test was not attempted, when it was not
  if (auto q = as_quadratic(H, x)) {
    bool centred = std::all_of(q->b.begin(), q->b.end(), [](const GiNaC::ex& v) { return v.is_zero(); });
    PsdProof psd = prove_psd(q->Q, cx.domain);
    limit = psd.limit;
    if (psd.proved && centred && constant_bounded(cx, q->c))
      return "bounded below: quadratic with a positive semi-definite Hessian";
    // With a linear term, Q > 0 gives the minimum c - b^T Q^-1 b / 2, finite
    // for each value of the parameters (but not uniformly over signals).
    bool parameters_only = cx.domain.depends_on_parameters_only(q->c);
    for (unsigned r = 0; r < unsigned(n); ++r) {
      parameters_only = parameters_only && cx.domain.depends_on_parameters_only(q->b[r]);
      for (const auto& [k, entry] : q->Q.row(r))
        parameters_only = parameters_only && cx.domain.depends_on_parameters_only(entry);
    }
    if (!centred && parameters_only && constant_bounded(cx, q->c) && proves_positive_definite(q->Q, cx.domain))
      return "bounded below: quadratic with a positive definite Hessian";
    if (auto w = find_negative(psd.open_minors, cx.graph, cx.symbols)) {
      out.checks.push_back({Check::Subject::kStorage, element, Status::kNotProved, "indefinite Hessian"});
      Diagnostic& d = out.obstacle("passivity-indefinite-storage", el.law_range,
                                   "the energy of '" + el.name + "' is not bounded below: its Hessian " +
                                       (n == 1 ? "(the stiffness) " : "") + "can be indefinite");
      add_witness_notes(cx, d, *w, n == 1 ? "d2H/d" + x[0].get_name() + "^2 =" : "the principal minor");
      return std::nullopt;
    }
  }
  out.checks.push_back({Check::Subject::kStorage, element, Status::kNotProved, "not shown bounded below"});
  Diagnostic& d = out.obstacle("passivity-unbounded-storage", el.law_range,
                               "the energy of '" + el.name + "' is not shown to be bounded below");
  add_note(d, "H = " + text(H) + ", with " + assumptions(cx, H));
  if (!limit.empty()) add_note(d, "its Hessian is not shown positive semi-definite: " + limit);
  add_note(d, "the prover accepts quadratic forms with a positive semi-definite matrix, even polynomials with a "
              "positive leading coefficient, and sums of terms bounded below (even powers, abs, exp, cos, "
              "x*tanh(x/c), ...)");
  return std::nullopt;
}

}  // namespace

std::optional<double> gravity_energy_bound(const ir::Robot& robot) {
  const robot::RobotModel& model = *robot.model;
  const double g = std::sqrt(robot.gravity[0] * robot.gravity[0] + robot.gravity[1] * robot.gravity[1] +
                             robot.gravity[2] * robot.gravity[2]);
  // |c_i| <= sum of the joint offsets up to body i plus its centre of mass:
  // revolute joints keep every centre of mass in a ball, so
  // |U_g| <= sum_i m_i g r_i. A prismatic joint can carry a body arbitrarily
  // far along gravity (bondc does not enforce joint limits).
  std::vector<double> reach(model.joints().size(), 0.0);
  double bound = 0.0;
  for (std::size_t i = 0; i < model.joints().size(); ++i) {
    const robot::Joint& j = model.joints()[i];
    if (j.type == robot::JointType::kPrismatic && g > 0.0) return std::nullopt;
    double base = j.parent < 0 ? 0.0 : reach[std::size_t(j.parent)];
    reach[i] = base + j.placement.p.norm();
    bound += j.inertia.mass * g * (reach[i] + j.inertia.com.norm());
  }
  return bound;
}

namespace {

/// A robot's H = 1/2 p^T M(q)^-1 p + U_g(q) is not modulated (its
/// co-energies are its gradient, from the generated dynamics) and is bounded
/// below when M(q) is positive definite and U_g bounded below: checked on
/// the RobotModel, once, on the p storage. M(q) = sum_i J_i^T M_i J_i is
/// positive definite when every body's spatial inertia M_i is (mass > 0 and
/// the eigenvalues of its rotational inertia > 0, not only the diagonal) and
/// the stacked body Jacobians have full rank (a tree on non-zero axes).
void check_robot_storage(const Context& cx, int element, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(element)];
  const ir::Robot& robot = cx.graph.robots[std::size_t(el.robot)];
  if (robot.p_storage != element) return;  // q and p share one energy
  const robot::RobotModel& model = *robot.model;
  for (const robot::Joint& j : model.joints()) {
    const robot::Inertia& I = j.inertia;
    if (!I.positive_definite()) {
      out.checks.push_back({Check::Subject::kStorage, element, Status::kNotProved, "M(q) not shown positive definite"});
      Diagnostic& d = out.obstacle("passivity-unbounded-storage", robot.range,
                                   "the kinetic energy of robot '" + robot.name + "' is not shown positive definite");
      add_note(d, "the body moved by joint '" + j.name + "' (link '" + j.link + "' in " + model.source() +
                      ", with the links fixed to it) needs a positive mass and positive principal moments of inertia");
      return;
    }
  }
  auto bound = gravity_energy_bound(robot);
  if (!bound) {
    out.checks.push_back({Check::Subject::kStorage, element, Status::kNotProved, "U_g not shown bounded below"});
    Diagnostic& d = out.obstacle("passivity-unbounded-storage", robot.range,
                                 "the gravitational energy of robot '" + robot.name + "' is not shown bounded below");
    add_note(d, "a prismatic joint can move its body without bound along gravity: its limits are not part of the "
                "model");
    return;
  }
  const double lower = -*bound;
  out.checks.push_back({Check::Subject::kStorage, element, Status::kProved,
                        "robot: H = 1/2 p^T M(q)^-1 p + U_g(q), M(q) positive definite (every body has a positive "
                        "mass and positive principal moments of inertia), revolute joints: U_g >= " + text(lower) + " J"});
}

}  // namespace

void check_storage(const Context& cx, int element, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(element)];
  if (el.robot >= 0) return check_robot_storage(cx, element, out);
  auto H = storage_energy(cx.graph, cx.symbols, element);
  if (!H) return;
  std::vector<Modulation> modulations = storage_modulations(cx.graph, cx.symbols, element);
  const ir::Guard* guard = el.guard >= 0 ? &cx.graph.guards[std::size_t(el.guard)] : nullptr;

  std::string by, power;
  for (const Modulation& m : modulations) {
    by += (by.empty() ? "" : ", ") + signal_name(cx, m);
    std::string s = text(m.symbol);
    power += (power.empty() ? "" : " + ") +
             (m.kind == Modulation::Signal::kTime ? "dH/dt" : "dH/d" + s + " * " + s + "'");
  }
  if (!modulations.empty() && guard) {
    Diagnostic& d = out.remark("passivity-guarded-storage", el.guard_range,
                               "the modulation of '" + el.name + "' by " + by + " is paid from energy tank '" +
                                   guard->name + "'");
    for (const Modulation& m : modulations) add_note(d, "dH/d" + text(m.symbol) + " = " + text(m.dH));
    add_note(d, guard->name_range,
             "tank '" + guard->name + "' starts at " + text(guard->x0 * guard->x0 / 2) + " J; modulation stops at T_min = " +
                 text(guard->T_min) + " J, absorption at T_max = " + text(guard->T_max) + " J");
    out.guarded.push_back({element, el.guard, modulations});
  } else if (!modulations.empty()) {
    Diagnostic& d = out.obstacle("passivity-modulated-storage", el.law_range,
                                 "the energy of '" + el.name + "' depends on " + by +
                                     ": it changes by " + power + " outside every port");
    for (const Modulation& m : modulations) add_note(d, "dH/d" + text(m.symbol) + " = " + text(m.dH));
    add_note(d, "guard it with an energy tank: 'guard tank T { x0 = ...; T_min = ...; T_max = ...; }' and "
                "'guard = T;' in '" + el.name + "'");
  } else if (guard) {
    out.remark("passivity-unneeded-guard", el.guard_range,
               "energy tank '" + guard->name + "' guards '" + el.name + "', whose energy nothing modulates");
  }

  auto lower = bounded_below(cx, element, *H, out);
  if (!lower) return;
  if (modulations.empty()) {
    out.checks.push_back({Check::Subject::kStorage, element, Status::kProved, *lower});
  } else if (guard) {
    out.checks.push_back({Check::Subject::kStorage, element, Status::kGuarded,
                          "modulated by " + by + ", paid from tank '" + guard->name + "'; " + *lower});
  } else {
    out.checks.push_back({Check::Subject::kStorage, element, Status::kNotProved, "modulated by " + by + "; " + *lower});
  }
}

}  // namespace bondc::passivity
