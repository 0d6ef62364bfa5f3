#include "ir/robot_element.h"

#include <utility>

namespace bondc::ir {
namespace {

Unit newton() { return Unit::joule() / Unit::base(Unit::kMetre); }

int add_element(Graph& g, Element e) {
  g.elements.push_back(std::move(e));
  return static_cast<int>(g.elements.size()) - 1;
}

// A bond from the joint junction into element `to` (slot 0): power flows
// into the storage, the damper and p1 of a frame MTF.
void bond_from_junction(Graph& g, int junction, int to, const std::string& name, SourceRange range) {
  Bond b;
  b.name = name;
  b.tail = junction;
  b.head = to;
  b.range = range;
  b.dim = g.elements[static_cast<std::size_t>(junction)].dim;
  g.bonds.push_back(b);
  int index = static_cast<int>(g.bonds.size()) - 1;
  g.elements[static_cast<std::size_t>(junction)].bonds.push_back(index);
  g.elements[static_cast<std::size_t>(to)].bonds[0] = index;
}

Element part(const RobotSpec& s, int robot, ElementKind kind, const std::string& suffix, int ports) {
  Element e;
  e.kind = kind;
  e.name = suffix.empty() ? s.name : s.name + "." + suffix;
  e.range = s.range;
  e.name_range = s.name_range;
  e.instance = s.instance;
  e.dim = s.model->dof();
  e.bonds.assign(static_cast<std::size_t>(ports), -1);
  e.robot = robot;
  return e;
}

}  // namespace

std::vector<Unit> urdf_coordinate_units(const robot::RobotModel& model) {
  std::vector<Unit> units;
  for (const robot::Joint& j : model.joints())
    units.push_back(j.type == robot::JointType::kRevolute ? Unit{} : Unit::base(Unit::kMetre));
  return units;
}

int add_robot(Graph& g, RobotSpec s) {
  const int robot = static_cast<int>(g.robots.size());
  const int n = s.model->dof();
  // Effort per coordinate: J per unit of the coordinate (N*m per rad, N per m).
  std::vector<Unit> torque;
  for (const Unit& u : s.coordinate_units) torque.push_back(Unit::joule() / u);
  const bool uniform = std::all_of(s.coordinate_units.begin(), s.coordinate_units.end(),
                                   [&](const Unit& u) { return u == s.coordinate_units.front(); });
  Robot r;
  r.joint_coordinate.resize(std::size_t(n));
  r.name = s.name;
  r.gravity = s.gravity;
  r.torque_limit = s.torque_limit;
  r.torque_rate_limit = s.torque_rate_limit;
  r.instance = s.instance;
  r.range = s.range;

  r.junction = add_element(g, part(s, robot, ElementKind::kOne, "", 0));

  // q per coordinate (a mixed chain has no common unit: the equations take
  // each component's from port_effort_units), p = M(q) q'.
  Element q = part(s, robot, ElementKind::kC, "q", 1);
  q.state = State{"q", uniform ? s.coordinate_units.front() : Unit{}, s.q0, s.range};
  q.law_kind = LawKind::kEnergy;
  q.port_effort_units = {torque};
  r.q_storage = add_element(g, std::move(q));
  Element p = part(s, robot, ElementKind::kI, "p", 1);
  p.state = State{"p", torque.empty() ? Unit{} : torque.front() * Unit::second(), std::vector<double>(std::size_t(n), 0.0),
                  s.range};
  p.law_kind = LawKind::kEnergy;
  p.port_effort_units = {torque};
  r.p_storage = add_element(g, std::move(p));
  bond_from_junction(g, r.junction, r.q_storage, s.name + ".q", s.range);
  bond_from_junction(g, r.junction, r.p_storage, s.name + ".p", s.range);

  // Viscous joint damping tau_i = d_i q'_i, as a linear resistor law.
  bool damped = false;
  for (const robot::Joint& j : s.model->joints()) damped = damped || (j.damping * s.damping_scale > 0.0);
  if (damped) {
    Element d = part(s, robot, ElementKind::kR, "damping", 1);
    d.law_kind = LawKind::kEffort;
    Expr rows;
    rows.kind = Expr::Kind::kList;
    for (int i = 0; i < n; ++i) {
      Expr row;
      row.kind = Expr::Kind::kList;
      for (int k = 0; k < n; ++k)
        row.args.push_back(Expr::constant(i == k ? s.model->joints()[std::size_t(i)].damping * s.damping_scale : 0.0));
      rows.args.push_back(std::move(row));
    }
    Expr flow;
    flow.kind = Expr::Kind::kFlow;
    flow.index = static_cast<int>(g.elements.size());
    Expr law;
    law.kind = Expr::Kind::kBinary;
    law.op = '*';
    law.args = {std::move(rows), std::move(flow)};
    d.law = std::move(law);
    d.law_range = s.range;
    d.port_effort_units = {torque};
    r.damper = add_element(g, std::move(d));
    bond_from_junction(g, r.junction, r.damper, s.name + ".damping", s.range);
  }
  r.model = std::move(s.model);
  g.robots.push_back(std::move(r));
  return robot;
}

int add_robot_frame(Graph& g, int robot, const std::string& frame, SourceRange where, int junction) {
  const Robot& r = g.robots[static_cast<std::size_t>(robot)];
  const int from = junction < 0 ? r.junction : junction;
  const Element& joints = g.elements[static_cast<std::size_t>(r.junction)];
  std::vector<Unit> joint_units = g.elements[static_cast<std::size_t>(r.q_storage)].port_effort_units[0];
  Element m;
  m.kind = ElementKind::kMTF;
  // A frame on projected torques is a port of its own, named after the
  // junction it hangs on.
  m.name = r.name + ".frame_" + frame + (junction < 0 ? "" : "_via_" + g.elements[std::size_t(from)].name);
  m.range = where;
  m.name_range = where;
  m.instance = joints.instance;
  m.dim = 0;  // p1 has the joint dimension, p2 six: fixed by infer_dimensions()
  m.bonds = {-1, -1};
  m.law_kind = LawKind::kModulus;
  m.robot = robot;
  m.robot_frame = frame;
  const Unit n = newton();
  const Unit nm = n * Unit::base(Unit::kMetre);
  m.port_effort_units = {std::move(joint_units), {n, n, n, nm, nm, nm}};
  std::string bond = m.name;
  int index = add_element(g, std::move(m));
  bond_from_junction(g, from, index, bond, where);
  return index;
}

}  // namespace bondc::ir
