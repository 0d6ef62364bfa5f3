#include "emit/equations_report.h"

#include <sstream>

#include "emit/json.h"
#include "symbolic/canonical.h"

namespace bondc {
namespace {

using equations::Equations;
using equations::ExternalPort;
using equations::StateVar;

std::string str(const GiNaC::ex& e) { return symbolic::canonical_string(e); }

std::string name_of(const GiNaC::ex& sym) { return GiNaC::ex_to<GiNaC::symbol>(sym).get_name(); }

std::string matrix_text(const symbolic::SparseMatrix& m, const std::string& indent) {
  std::ostringstream s;
  for (unsigned r = 0; r < m.rows(); ++r) {
    s << indent << "[ ";
    for (unsigned c = 0; c < m.cols(); ++c) s << (c ? ", " : "") << str(m(r, c));
    s << " ]\n";
  }
  return s.str();
}


std::string list(const std::vector<GiNaC::realsymbol>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + name_of(v[i]);
  return s;
}

}  // namespace

void write_equations_text(std::ostream& out, const ir::Graph& g, const Equations& eq) {
  out << "model " << eq.model << ": " << (eq.is_dae() ? "DAE" : "explicit port-Hamiltonian ODE") << ", "
      << eq.states.size() << " states, " << eq.ports.size() << " external ports\n\n";
  out << "state x (co-energy dH/dx):\n";
  for (const StateVar& v : eq.states)
    out << "  " << name_of(v.x) << " [" << v.unit.str() << "] = " << v.initial
        << (v.independent ? "" : "  (dependent: derivative causality)") << "    dH/dx = " << str(v.dH) << "\n";
  out << "\nH = " << str(eq.H) << "\n\nexternal ports (u imposed by the environment, y its conjugate):\n";
  for (const ExternalPort& p : eq.ports) {
    out << "  " << p.name << ": u = " << list(p.u) << " (" << (p.effort_in ? "effort" : "flow") << ") = ";
    for (std::size_t k = 0; k < p.value.size(); ++k) out << (k ? ", " : "") << str(p.value[k]);
    out << "\n";
  }
  if (eq.ph) {
    out << "\nx' = (J - R) dH/dx + (G - P) u,  y = (G + P)^T dH/dx + (M + S) u\n";
    out << "J =\n" << matrix_text(eq.ph->J, "  ") << "R =\n" << matrix_text(eq.ph->R, "  ");
    out << "G =\n" << matrix_text(eq.ph->G, "  ");
    for (const auto& [name, m] : {std::pair{"P", &eq.ph->P}, {"M", &eq.ph->M}, {"S", &eq.ph->S}})
      if (!m->is_zero()) out << name << " =\n" << matrix_text(*m, "  ");
  } else {
    out << "\nno port-Hamiltonian matrix form: " << eq.ph_missing_reason << "\n";
  }
  out << "\n" << (eq.is_dae() ? "DAE" : "explicit equations") << ":\n";
  for (std::size_t i = 0; i < eq.states.size(); ++i)
    if (eq.states[i].independent) out << "  der(" << name_of(eq.states[i].x) << ") = " << str(eq.xdot[i]) << "\n";
  if (eq.is_dae()) {
    out << "  algebraic unknowns: ";
    std::string sep;
    for (const StateVar& v : eq.states)
      if (!v.independent) {
        out << sep << name_of(v.xdot);
        sep = ", ";
      }
    for (const auto& w : eq.w) {
      out << sep << name_of(w);
      sep = ", ";
    }
    out << "\n";
    for (std::size_t i = 0; i < eq.residuals.size(); ++i)
      out << "  0 = " << str(eq.residuals[i]) << "    // " << eq.residual_reasons[i] << "\n";
  }
  for (const equations::Tank& t : eq.tanks) {
    out << "\nenergy tank " << t.name << " (x_t = " << name_of(t.x) << ", T = x_t^2/2, x_t(0) = " << t.x0
        << ", T_min = " << t.T_min << " J, T_max = " << t.T_max << " J) guards";
    for (int e : t.guarded) out << " '" << g.elements[std::size_t(e)].name << "'";
    out << ":\n  der(" << name_of(t.tau) << ") = s,  der(" << name_of(t.x) << ") = -s*P_mod/" << name_of(t.x)
        << ",  s = clamp((T - T_min)/T_min, 0, 1) while P_mod > 0, else 1\n  P_mod = " << str(t.P_mod) << "\n";
  }
  for (const equations::RobotTerms& r : eq.robots) {
    const ir::Robot& robot = g.robots[std::size_t(r.robot)];
    const ir::Element& q = g.elements[std::size_t(robot.q_storage)];
    out << "\nrobot " << robot.name << " (" << q.dim << " joints), terms from its generated dynamics:\n"
        << "  " << name_of(r.H) << " = 1/2 p^T M(q)^-1 p + U_g(q)\n"
        << "  dH_" << symbolic::identifier(q.name) << "_* = dH/dq = g(q) - dT/dq at constant q'\n"
        << "  dH_" << symbolic::identifier(g.elements[std::size_t(robot.p_storage)].name)
        << "_* = dH/dp = M(q)^-1 p = q'\n";
    for (const auto& f : r.frames)
      out << "  J_" << symbolic::identifier(g.elements[std::size_t(f.element)].name) << "_* = J_b(q) of frame '"
          << f.frame << "' (6 x " << q.dim << ", twist (v, w) in the frame's axes)\n";
    for (std::size_t k = 0; k < r.theta.size(); ++k)
      if (robot.joint_coordinate[k])
        out << "  joint " << k << ": theta = " << str(r.theta[k]) << "  (M_q = Phi M Phi, Phi = diag(dtheta/dq))\n";
  }
  out << "\noutputs:\n";
  for (const ExternalPort& p : eq.ports)
    for (std::size_t k = 0; k < p.y.size(); ++k)
      out << "  y_" << name_of(p.u[k]).substr(2) << " = " << str(p.y[k]) << "\n";
  out << "\nsupplied power:\n";
  for (const ExternalPort& p : eq.ports) out << "  " << p.name << ": " << str(p.power) << "\n";
  out << "dissipated power: " << str(eq.dissipated_power) << "\n";
}

void write_equations_json(std::ostream& out, const ir::Graph& g, const Equations& eq) {
  JsonWriter w(out);
  auto strings = [&](const std::vector<GiNaC::ex>& v) {
    w.begin_array();
    for (const GiNaC::ex& e : v) w.value(str(e));
    w.end_array();
  };
  auto matrix = [&](const symbolic::SparseMatrix& m) {
    w.begin_array();
    for (unsigned r = 0; r < m.rows(); ++r) {
      w.begin_array();
      for (unsigned c = 0; c < m.cols(); ++c) w.value(str(m(r, c)));
      w.end_array();
    }
    w.end_array();
  };
  w.begin_object();
  w.key("model").value(eq.model);
  w.key("form").value(eq.is_dae() ? "dae" : "ode");
  w.key("states").begin_array();
  for (const StateVar& v : eq.states) {
    w.begin_object();
    w.key("name").value(name_of(v.x));
    w.key("element").value(g.elements[std::size_t(v.element)].name);
    w.key("unit").value(v.unit.str());
    w.key("initial").value(v.initial);
    w.key("independent").value(v.independent);
    w.key("dH").value(str(v.dH));
    w.end_object();
  }
  w.end_array();
  w.key("H").value(str(eq.H));
  w.key("ports").begin_array();
  for (const ExternalPort& p : eq.ports) {
    w.begin_object();
    w.key("element").value(p.name);
    w.key("imposes").value(p.effort_in ? "effort" : "flow");
    w.key("u").begin_array();
    for (const auto& u : p.u) w.value(name_of(u));
    w.end_array();
    w.key("value");
    strings(p.value);
    w.key("y");
    strings(p.y);
    w.key("power").value(str(p.power));
    w.end_object();
  }
  w.end_array();
  w.key("ph");
  if (eq.ph) {
    w.begin_object();
    for (const auto& [name, m] : {std::pair{"J", &eq.ph->J}, {"R", &eq.ph->R}, {"G", &eq.ph->G},
                                  {"P", &eq.ph->P}, {"M", &eq.ph->M}, {"S", &eq.ph->S}}) {
      w.key(name);
      matrix(*m);
    }
    w.end_object();
  } else {
    w.begin_object().end_object();
  }
  w.key("ph_missing").value(eq.ph_missing_reason);
  w.key("xdot");
  strings(eq.xdot);
  w.key("algebraic").begin_array();
  for (const StateVar& v : eq.states)
    if (!v.independent) w.value(name_of(v.xdot));
  for (const auto& a : eq.w) w.value(name_of(a));
  w.end_array();
  w.key("residuals").begin_array();
  for (std::size_t i = 0; i < eq.residuals.size(); ++i) {
    w.begin_object();
    w.key("expr").value(str(eq.residuals[i]));
    w.key("reason").value(eq.residual_reasons[i]);
    w.end_object();
  }
  w.end_array();
  w.key("resistors").begin_array();
  for (const equations::ResistorPort& r : eq.resistors) {
    w.begin_object();
    w.key("element").value(g.elements[std::size_t(r.element)].name);
    w.key("torn").value(r.torn);
    w.key("e");
    strings(r.e);
    w.key("f");
    strings(r.f);
    w.end_object();
  }
  w.end_array();
  w.key("dissipated_power").value(str(eq.dissipated_power));
  w.key("tanks").begin_array();
  for (const equations::Tank& t : eq.tanks) {
    w.begin_object();
    w.key("name").value(t.name);
    w.key("tau").value(name_of(t.tau));
    w.key("x").value(name_of(t.x));
    w.key("x0").value(t.x0);
    w.key("T_min").value(t.T_min);
    w.key("T_max").value(t.T_max);
    w.key("P_mod").value(str(t.P_mod));
    w.key("guards").begin_array();
    for (int e : t.guarded) w.value(g.elements[std::size_t(e)].name);
    w.end_array();
    w.end_object();
  }
  w.end_array();
  w.key("robots").begin_array();
  for (const equations::RobotTerms& r : eq.robots) {
    const ir::Robot& robot = g.robots[std::size_t(r.robot)];
    w.begin_object();
    w.key("name").value(robot.name);
    w.key("H").value(name_of(r.H));
    w.key("q_state").value(r.q_state);
    w.key("p_state").value(r.p_state);
    w.key("frames").begin_array();
    for (const auto& f : r.frames) w.value(f.frame);
    w.end_array();
    w.key("joint_coordinates");
    strings(r.theta);
    w.end_object();
  }
  w.end_array();
  w.end_object();
  w.finish();
}

}  // namespace bondc
