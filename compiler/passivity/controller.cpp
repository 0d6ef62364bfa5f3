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
//  - NullspaceProjection: f2 = f1, e1 = N(q) e2 is not power continuous
//    (e1^T f1 = e2^T N^T f1, not e2^T f2; sec. 3.2.2, fig. 3.3), so no
//    passivity argument goes through it: an obstacle.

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
      out.checks.push_back({Check::Subject::kStorage, c.element, Status::kProved, detail});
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
    case ir::ControllerKind::kNullspaceProjection: {
      const ir::Element& task = cx.graph.elements[std::size_t(cx.equations.controllers[std::size_t(c.spring)].element)];
      out.checks.push_back({Check::Subject::kPowerContinuity, c.element, Status::kNotProved,
                            "e1 = N(q) e2, f2 = f1: not power continuous"});
      Diagnostic& d = out.obstacle("passivity-power-continuity", el.range,
                                   "NullspaceProjection '" + el.name + "' is not power continuous");
      add_note(d, "it projects the torques of the elements below it (e1 = N(q) e2, eq. 3.16) but passes the joint "
                  "velocities unchanged (f2 = f1): the power e2^T N^T q' it delivers to the robot is not the power "
                  "e2^T q' those elements receive (sec. 3.2.2)");
      add_note(d, "N is the dynamically consistent projector of the task of '" + task.name +
                      "' (eq. 3.15); the energy the projection creates is bounded by nothing in the model: "
                      "guard it (an energy tank) or shape the impedances instead (sec. 3.4)");
      return;
    }
    case ir::ControllerKind::kNone: return;
  }
}

}  // namespace bondc::passivity
