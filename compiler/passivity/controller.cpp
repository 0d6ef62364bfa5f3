// Controller elements (equations::ControllerTerms): their laws come from the
// runtime kernels, so what the passivity argument needs of them is stated
// from the kernels' construction, with the parameters' ranges checked here.
//  - CartesianSpring: a storage with energy U = 1/2 dp^T K_p dp +
//    2 eps^T K_eps eps (eq. 3.8), a function of the frame's pose; its wrench
//    is minus U's gradient along the body twist (eqs. D.7, D.14; kernel
//    tests), so its port power is dU/dt at a fixed equilibrium. U >= 0 when
//    K_p, K_eps >= 0. A moving equilibrium supplies dU/dt|_q: the trajectory
//    is then a port of the model.
//  - GravityCompensation: a storage with energy -U_g(q), bounded below by
//    -max |U_g|.
//  - JointSpring: a storage with energy 1/2 (q - q_rest)^T K (q - q_rest),
//    its torque the law -K (q - q_rest) itself; U >= 0 when K >= 0.
//  - CartesianDamper: e = B f with B = B^T >= 0 by construction (eq. 3.34's
//    negative eigenvalues clamped, kernel flag kIndefinite).
//  - A shaped CartesianSpring (sec. 3.4): its stiffness K'(q) is scaled
//    along the principal directions of Lambda^{ic}(q)^-1, so its energy is
//    modulated; a guard (the hierarchical passivity check of sec. 3.4.6, or
//    an energy tank) pays for every increase from dissipated energy, else
//    nothing bounds the energy the modulation injects (eq. 3.50).
//  - NullspaceDamper: e = beta_ns U_0 U_0^T f, positive semi-definite for
//    beta_ns >= 0 (eqs. 3.38-3.40).
//  - EnergyBudget: scales the potentials by kappa(t), holds the
//    trajectories' time and switches on a joint potential about a stored q*:
//    the controlled energy is bounded, T + kappa U <= L_max while T <=
//    L_max (eqs. 4.8-4.10), but raising kappa (and moving q*) changes the
//    stored energy without port power, so passivity is not shown.
//  - NullspaceProjection: f2 = f1, e1 = N(q) e2 is not power continuous
//    (e1^T f1 = e2^T N^T f1, not e2^T f2; sec. 3.2.2, fig. 3.3), so no
//    passivity argument goes through it: an obstacle.
//  - DynamicDecoupling: f2 = f1, e1 = Lambda(q) Lambda_d^-1 e2 (sec. 3.5),
//    likewise not power continuous: an obstacle.

#include <algorithm>
#include <initializer_list>

#include "passivity/checks.h"

namespace bondc::passivity {
namespace {

// A spring's energy `energy` (text) is >= 0 when the diagonal stiffnesses in
// `fields` are: true when shown, else the obstacle with the entries not shown.
bool stiffness_nonnegative(const Context& cx, const equations::ControllerTerms& c,
                           std::initializer_list<const char*> fields, const std::string& energy, Report& out) {
  std::vector<std::string> unshown;
  for (const char* field : fields)
    if (const std::vector<GiNaC::ex>* K = c.field(field))
      for (const GiNaC::ex& k : *K)
        if (!proves_nonnegative(k, cx.domain) && std::find(unshown.begin(), unshown.end(), text(k)) == unshown.end())
          unshown.push_back(text(k));
  if (unshown.empty()) return true;
  std::string unproved;
  for (const std::string& k : unshown) unproved += (unproved.empty() ? "" : ", ") + k;
  const ir::Element& el = cx.graph.elements[std::size_t(c.element)];
  out.checks.push_back({Check::Subject::kStorage, c.element, Status::kNotProved, "stiffness not shown non-negative"});
  Diagnostic& d = out.obstacle("passivity-indefinite-storage", el.range,
                               "the stiffness of " + std::string(ir::display_kind(el)) + " '" + el.name +
                                   "' is not shown non-negative");
  add_note(d, "its energy " + energy + " is bounded below only for non-negative stiffness; not shown for " + unproved);
  add_note(d, "declare the stiffness parameters with a range, e.g. 'in [0, inf]'");
  return false;
}

// The modulation of a shaped spring: paid by its guard (a remark, the
// verdict passive-with-guard) or an obstacle naming the modulated stiffness.
void check_shaping(const Context& cx, const equations::ControllerTerms& c, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(c.element)];
  const ir::Element& above =
      cx.graph.elements[std::size_t(cx.equations.controllers[std::size_t(c.shaped_under)].element)];
  const std::string stiffness = "the stiffness of CartesianSpring '" + el.name + "'";
  const std::string scalings =
      c.acts("K_p") && c.acts("K_eps") ? "constrained task masses, eqs. 3.21-3.25, and inertias, eqs. 3.28-3.32"
      : c.acts("K_eps")              ? "constrained task inertias, eqs. 3.28-3.32"
                                   : "constrained task masses, eqs. 3.21-3.25";
  const std::string how = "it is scaled along the principal directions of its consistent mobility "
                          "Lambda^{ic}(q)^-1 under the tasks above it (" + scalings + ")";
  if (c.guard < 0) {
    out.checks.push_back({Check::Subject::kStorage, c.element, Status::kNotProved,
                          "stiffness modulated by impedance shaping, no guard"});
    Diagnostic& d = out.obstacle("passivity-modulated-storage", el.shaped_under_range,
                                 stiffness + " is modulated by impedance shaping under '" + above.name + "'");
    add_note(d, how);
    add_note(d, "raising it injects the energy c x^T (K' - K^pre') x at the current displacement, which no port "
                "supplies (eq. 3.50): the controller can be active");
    add_note(d, "guard it: 'guard passivity_check check {}' and 'guard = check;' in '" + el.name +
                    "' (sec. 3.4.6), or an energy tank");
    return;
  }
  const ir::Guard& guard = cx.graph.guards[std::size_t(c.guard)];
  const bool tank = guard.kind == ir::GuardKind::kTank;
  const std::string by = tank ? "energy tank '" + guard.name + "'" : "passivity check '" + guard.name + "'";
  out.checks.push_back({Check::Subject::kStorage, c.element, Status::kGuarded,
                        "stiffness modulated by impedance shaping, increases paid by " + by});
  Diagnostic& d = out.remark("passivity-guarded-storage", el.guard_range,
                             stiffness + " is modulated by impedance shaping and guarded by " + by);
  add_note(d, how);
  if (tank)
    add_note(d, guard.name_range,
             "tank '" + guard.name + "' starts at " + text(guard.x0 * guard.x0 / 2) +
                 " J and pays an increase only while it stays above T_min = " + text(guard.T_min) +
                 " J; the dampers' dissipation refills it up to T_max = " + text(guard.T_max) + " J");
  else
    add_note(d, guard.name_range,
             "check '" + guard.name + "' admits an increase only while the energy the dampers dissipated covers "
             "it, holding the lowest-priority spring at its previous stiffness first (fig. 3.8); " +
                 (guard.budget_max > 0 ? "it keeps up to " + text(guard.budget_max) + " J of dissipation for later"
                                       : std::string("each period's dissipation pays that period's increases "
                                                     "(eq. 3.52)")));
  out.guarded.push_back({c.element, c.guard, {}});
}

// The name of the spring whose task a projection or decoupling acts on.
std::string task_name(const Context& cx, const equations::ControllerTerms& c) {
  return cx.graph.elements[std::size_t(cx.equations.controllers[std::size_t(c.spring)].element)].name;
}

// A modulated transformer `el` that passes its first port's flow unchanged
// but not the effort: the check and the obstacle at the element, with why
// (`relation`, its power) and what its modulus is.
void not_power_continuous(const equations::ControllerTerms& c, const ir::Element& el, const std::string& relation,
                          const std::string& power, const std::string& modulus, Report& out) {
  out.checks.push_back(
      {Check::Subject::kPowerContinuity, c.element, Status::kNotProved, relation + ": not power continuous"});
  Diagnostic& d = out.obstacle("passivity-power-continuity", el.range,
                               std::string(ir::controller_kind_name(c.kind)) + " '" + el.name +
                                   "' is not power continuous");
  add_note(d, power);
  add_note(d, modulus);
}

}  // namespace

void check_controller_element(const Context& cx, const equations::ControllerTerms& c, Report& out) {
  const ir::Element& el = cx.graph.elements[std::size_t(c.element)];
  const ir::Robot& robot = cx.graph.robots[std::size_t(c.robot)];
  switch (c.kind) {
    case ir::ControllerKind::kCartesianSpring: {
      if (!stiffness_nonnegative(cx, c, {"K_p", "K_eps"}, "1/2 dp^T K_p dp + 2 eps^T K_eps eps", out)) return;
      std::string detail =
          "frame energy U = 1/2 dp^T K_p dp + 2 eps^T K_eps eps >= 0 (K_p, K_eps diagonal >= 0); its wrench is "
          "-dU along the body twist (eqs. D.7, D.14)";
      if (c.moving) detail += "; the equilibrium moves with t: the trajectory supplies dU/dt at fixed q (a port)";
      if (c.shaped_under >= 0) return check_shaping(cx, c, out);
      out.checks.push_back({Check::Subject::kStorage, c.element, Status::kProved, detail});
      if (c.guard >= 0) {
        const ir::Guard& guard = cx.graph.guards[std::size_t(c.guard)];
        out.remark("passivity-unneeded-guard", el.guard_range,
                   "'" + guard.name + "' guards CartesianSpring '" + el.name + "', whose stiffness nothing modulates");
      }
      return;
    }
    case ir::ControllerKind::kGravityCompensation: {
      auto bound = gravity_energy_bound(robot);
      if (!bound) {
        out.checks.push_back({Check::Subject::kStorage, c.element, Status::kNotProved, "-U_g not shown bounded below"});
        Diagnostic& d = out.obstacle("passivity-unbounded-storage", el.range,
                                     "the energy -U_g of gravity compensation '" + el.name +
                                         "' is not shown bounded below");
        add_note(d, "robot '" + robot.name + "' has a prismatic joint along gravity, whose limits are not modelled");
        return;
      }
      out.checks.push_back({Check::Subject::kStorage, c.element, Status::kProved,
                            "g(q) = dU_g/dq: energy -U_g(q) >= " + text(-*bound) + " J (revolute joints)"});
      return;
    }
    case ir::ControllerKind::kJointSpring: {
      if (!stiffness_nonnegative(cx, c, {"K"}, "1/2 (q - q_rest)^T K (q - q_rest)", out)) return;
      out.checks.push_back({Check::Subject::kStorage, c.element, Status::kProved,
                            "joint energy 1/2 (q - q_rest)^T K (q - q_rest) >= 0 (K diagonal >= 0); its torque is "
                            "-dU/dq"});
      return;
    }
    case ir::ControllerKind::kCartesianDamper:
      out.checks.push_back({Check::Subject::kResistor, c.element, Status::kProved,
                            "e = B(q) f, B symmetric positive semi-definite by construction (eq. 3.34, negative "
                            "eigenvalues clamped to zero)"});
      return;
    case ir::ControllerKind::kNullspaceDamper: {
      const std::vector<GiNaC::ex>* beta = c.field("beta_ns");
      if (beta && proves_nonnegative(beta->front(), cx.domain)) {
        out.checks.push_back({Check::Subject::kResistor, c.element, Status::kProved,
                              "e = beta_ns U_0 U_0^T f, positive semi-definite (beta_ns >= 0; eqs. 3.38-3.40)"});
        return;
      }
      out.checks.push_back({Check::Subject::kResistor, c.element, Status::kNotProved, "beta_ns not shown >= 0"});
      Diagnostic& d = out.obstacle("passivity-unproved-dissipation", el.range,
                                   "the damping beta_ns of NullspaceDamper '" + el.name + "' is not shown non-negative");
      add_note(d, "declare it with a range, e.g. 'param beta_ns: N*m*s = 1.2 in [0, inf];'");
      return;
    }
    case ir::ControllerKind::kEnergyBudget: {
      // L_max as a number: a parameter's value (the budget is a constant).
      std::string bound = "0.52 J";
      if (const std::vector<GiNaC::ex>* L = c.field("L_max")) {
        GiNaC::ex value = L->front();
        for (std::size_t k = 0; k < cx.graph.params.size(); ++k)
          value = value.subs(cx.symbols.param(int(k)) == cx.graph.params[k].value);
        const GiNaC::ex number = value.evalf();
        bound = (GiNaC::is_a<GiNaC::numeric>(number) ? text(GiNaC::ex_to<GiNaC::numeric>(number).to_double())
                                                     : text(value)) + " J";
      }
      out.checks.push_back({Check::Subject::kStorage, c.element, Status::kNotProved,
                            "controlled energy L_c = T + kappa U <= L_max = " + bound +
                                " while T <= L_max (eqs. 4.8-4.10); kappa modulates the potentials"});
      Diagnostic& d = out.obstacle("passivity-modulated-storage", el.range,
                                   "EnergyBudget '" + el.name + "' modulates the potentials of robot '" + robot.name +
                                       "' by kappa(t)");
      add_note(d, "it bounds the controlled energy instead: L_c = T + kappa U <= L_max = " + bound +
                      " whenever the kinetic energy T <= L_max (eqs. 4.8, 4.10), the bound ISO/TS 15066 sets on a "
                      "collision (sec. 4.3)");
      add_note(d, "raising kappa again after a collision, and the joint potential about the stored q* (eq. 4.12), "
                  "change the stored energy without power at a port, so no storage function is shown");
      out.remark("passivity-energy-budget", el.range,
                 "EnergyBudget '" + el.name + "' bounds the controlled energy: L_c <= " + bound + " while T <= " +
                     bound);
      return;
    }
    case ir::ControllerKind::kNullspaceProjection: {
      const std::string task = task_name(cx, c);
      not_power_continuous(c, el, "e1 = N(q) e2, f2 = f1",
                           "it projects the torques of the elements below it (e1 = N(q) e2, eq. 3.16) but passes the "
                           "joint velocities unchanged (f2 = f1): the power e2^T N^T q' it delivers to the robot is not "
                           "the power e2^T q' those elements receive (sec. 3.2.2)",
                           "N is the dynamically consistent projector of the task of '" + task +
                               "' (eq. 3.15); the energy the projection creates is bounded by nothing in the model: "
                               "guard it (an energy tank) or shape the impedances instead (sec. 3.4)",
                           out);
      return;
    }
    case ir::ControllerKind::kDynamicDecoupling: {
      const std::string task = task_name(cx, c);
      not_power_continuous(c, el, "e1 = Lambda(q) Lambda_d^-1 e2, f2 = f1",
                           "it scales the wrench of the elements below it by the task inertia (e1 = Lambda(q) "
                           "Lambda_d^-1 e2, sec. 3.5) but passes the twist unchanged (f2 = f1): the power it delivers "
                           "to the frame is not the power those elements receive",
                           "Lambda is the task inertia of '" + task +
                               "' on the rows its stiffness acts on; the potential of the spring below no longer "
                               "bounds the energy supplied to the robot",
                           out);
      return;
    }
    case ir::ControllerKind::kNone: return;
  }
}

}  // namespace bondc::passivity
