#include "codegen/model_codegen.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "codegen/cpp_expr_writer.h"
#include "codegen/params_struct.h"
#include "codegen/robot_embedding.h"
#include "symbolic/symbols.h"

namespace bondc::codegen {
namespace {

using GiNaC::ex;
using equations::Equations;

std::string sym_name(const ex& e) { return GiNaC::ex_to<GiNaC::symbol>(e).get_name(); }

std::string quoted_list(const std::vector<std::string>& items) {
  if (items.empty()) return "nullptr";
  std::string s = "{";
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", \"" : "\"") + items[i] + "\"";
  return s + "}";
}

class Generator {
 public:
  Generator(const ir::Graph& g, const Equations& eq, const ModelCodegenOptions& o) : g_(g), eq_(eq), o_(o) {
    cls_ = symbolic::identifier(g.model);
    for (std::size_t i = 0; i < g.params.size(); ++i)
      symbol_[symbolic::identifier(g.params[i].name)] = "p_." + symbolic::identifier(g.params[i].name);
    for (std::size_t i = 0; i < g.inputs.size(); ++i) {
      symbol_[symbolic::identifier(g.inputs[i].name)] = "u[" + std::to_string(i) + "]";
      inputs_.push_back(g.inputs[i].name + " [" + g.inputs[i].unit.str() + "]");
      input_names_.push_back(g.inputs[i].name);
    }
    // Top-level ports are inputs too: the environment imposes their u.
    for (const equations::ExternalPort& p : eq.ports) {
      if (g.elements[std::size_t(p.element)].kind != ir::ElementKind::kPort) continue;
      for (const auto& u : p.u) {
        symbol_[sym_name(u)] = "u[" + std::to_string(input_names_.size()) + "]";
        input_names_.push_back(sym_name(u));
        inputs_.push_back(sym_name(u) + " (port " + p.name + ", " + (p.effort_in ? "effort" : "flow") + " [" +
                          (p.effort_in ? p.effort_unit : p.flow_unit).str() + "])");
      }
    }
    for (std::size_t i = 0; i < eq.states.size(); ++i) {
      const auto& st = eq.states[i];
      symbol_[sym_name(st.x)] = "x[" + std::to_string(i) + "]";
      symbol_[sym_name(st.xdot)] = "xdot[" + std::to_string(i) + "]";
      states_.push_back({sym_name(st.x), st.unit.str(), st.initial, st.independent,
                         st.independent ? "" : " (dependent: derivative causality)"});
    }
    // Each tank adds its effective time and its state after the storage.
    for (const equations::Tank& tk : eq.tanks) {
      symbol_[sym_name(tk.tau)] = "x[" + std::to_string(states_.size()) + "]";
      states_.push_back({sym_name(tk.tau), "s", 0.0, true, " (effective time of the storage tank " + tk.name + " guards)"});
      symbol_[sym_name(tk.x)] = "x[" + std::to_string(states_.size()) + "]";
      states_.push_back({sym_name(tk.x), "J^(1/2)", tk.x0, true, " (tank " + tk.name + ", energy x^2/2)"});
    }
    for (std::size_t j = 0; j < eq.w.size(); ++j) symbol_[sym_name(eq.w[j])] = "w[" + std::to_string(j) + "]";
    // A robot's terms come from its generated dynamics (robot_terms_<id>()).
    for (const equations::RobotTerms& r : eq.robots) {
      std::string v = "r_" + robot_id(r) + ".";
      symbol_[sym_name(r.H)] = v + "H";
      for (std::size_t k = 0; k < dof(r); ++k) {
        symbol_[sym_name(eq.states[std::size_t(r.q_state) + k].z)] = v + "dH_dq[" + std::to_string(k) + "]";
        symbol_[sym_name(eq.states[std::size_t(r.p_state) + k].z)] = v + "qd[" + std::to_string(k) + "]";
      }
      for (const auto& f : r.frames)
        for (unsigned row = 0; row < f.J.rows(); ++row)
          for (unsigned col = 0; col < f.J.cols(); ++col)
            symbol_[sym_name(f.J(row, col))] =
                v + "J_" + symbolic::identifier(f.frame) + "(" + std::to_string(row) + ", " + std::to_string(col) + ")";
    }
    symbol_["t"] = "t";
    for (const equations::ExternalPort& p : eq.ports)
      for (std::size_t k = 0; k < p.u.size(); ++k)
        outputs_.push_back("y_" + sym_name(p.u[k]).substr(2));
  }

  GeneratedModel run() {
    GeneratedModel out;
    if (!eq_.controllers.empty()) {
      out.error = "'" + g_.model + "' has controller elements: `bondc generate` makes it a controller class "
                  "(step(t, q, qd, tau)), which `bondc experiment` runs in closed loop on the Simbody robot; "
                  "this version does not simulate controller elements inside a bond-graph model";
      return out;
    }
    if (dae() && !eq_.robots.empty()) {
      out.error = "a robot in a DAE model is not supported by this version: " + eq_.residual_reasons.front();
      return out;
    }
    if (dae() && !eq_.tanks.empty()) {
      out.error = "energy tanks in a DAE model are not supported by this version";
      return out;
    }
    for (const equations::Tank& tk : eq_.tanks)
      if (!tk.unsupported.empty()) {
        out.error = "cannot generate the energy tank '" + tk.name + "': " + tk.unsupported +
                    "; this version guards storage modulated by time (t) only";
        return out;
      }
    out.class_name = cls_;
    out.header = header();
    out.source = source();
    if (!unbound_.empty()) out.error = "internal: no C++ name for '" + unbound_.front() + "'";
    return out;
  }

 private:
  bool dae() const { return eq_.is_dae(); }

  std::string banner() const {
    return "// Generated by bondc from " + o_.source_label + " (model " + g_.model + "). Do not edit.\n" +
           "// Regenerate: " + o_.command_line + "\n";
  }

  // The argument list of the functions that see the whole solution.
  std::string solution_args() const {
    return dae() ? "double t, const State& x, const State& xdot, const Algebraic& w, const Input& u"
                 : "double t, const State& x, const Input& u";
  }

  std::string header() const {
    std::ostringstream h;
    h << banner() << "#pragma once\n\n#include <Eigen/Core>\n\n#include \"bondc/sim/model_abi.h\"\n\n";
    h << "namespace " << o_.cpp_namespace << " {\n\n";
    h << "/// " << g_.model << ": " << (dae() ? "a DAE" : "an explicit port-Hamiltonian ODE") << " with "
      << states_.size() << " states and " << eq_.ports.size() << " external ports.\n";
    if (dae())
      for (const std::string& r : eq_.residual_reasons) h << "/// DAE because " << r << ".\n";
    h << "///\n/// State x (SI units):\n";
    for (std::size_t i = 0; i < states_.size(); ++i)
      h << "///   x[" << i << "] " << states_[i].name << " [" << states_[i].unit << "]" << states_[i].note << "\n";
    h << "/// Inputs u:" << (inputs_.empty() ? " none" : "") << "\n";
    for (std::size_t i = 0; i < inputs_.size(); ++i) h << "///   u[" << i << "] " << inputs_[i] << "\n";
    h << "/// Outputs y (the conjugate variable at each external port):\n";
    for (std::size_t i = 0; i < outputs_.size(); ++i) h << "///   y[" << i << "] " << outputs_[i] << "\n";
    h << "class " << cls_ << " {\n public:\n";
    h << "  static constexpr int kStates = " << states_.size() << ";\n";
    h << "  static constexpr int kAlgebraic = " << eq_.w.size() << ";\n";
    h << "  static constexpr int kInputs = " << inputs_.size() << ";\n";
    h << "  static constexpr int kPorts = " << eq_.ports.size() << ";\n";
    h << "  static constexpr int kOutputs = " << outputs_.size() << ";\n";
    h << "  static constexpr bool kIsDae = " << (dae() ? "true" : "false") << ";\n\n";
    h << params_struct(g_);
    h << "  using State = Eigen::Matrix<double, kStates, 1>;\n";
    h << "  using Algebraic = Eigen::Matrix<double, kAlgebraic, 1>;\n";
    h << "  using Input = Eigen::Matrix<double, kInputs, 1>;\n";
    h << "  using Output = Eigen::Matrix<double, kOutputs, 1>;\n";
    h << "  using PortPowers = Eigen::Matrix<double, kPorts, 1>;\n";
    if (dae()) h << "  using Residual = Eigen::Matrix<double, kStates + kAlgebraic, 1>;\n";
    h << "\n  " << cls_ << "() = default;\n";
    h << "  explicit " << cls_ << "(const Params& params) noexcept : p_(params) {}\n";
    h << "  const Params& params() const noexcept { return p_; }\n";
    h << "  Params& params() noexcept { return p_; }\n\n";
    h << "  /// The initial state declared in the model.\n  static State initial_state() noexcept;\n";
    h << "  /// Total stored energy H, J (a modulated storage makes it depend on t and u).\n";
    h << "  double hamiltonian(double t, const State& x, const Input& u) const noexcept;\n";
    if (dae()) {
      h << "  /// Residual F(t, x, x', w, u) of the DAE: rows 0..kStates-1 belong to the\n"
           "  /// states (x' - f for independent ones, the constraint for dependent ones),\n"
           "  /// the rest to the algebraic unknowns w.\n";
      h << "  void residual(" << solution_args() << ", Residual& res) const noexcept;\n";
    } else {
      h << "  /// x' = (J - R) dH/dx + (G - P) u with the port laws closed.\n";
      h << "  void derivatives(double t, const State& x, const Input& u, State& xdot) const noexcept;\n";
    }
    h << "  /// The conjugate port variables y.\n";
    h << "  void outputs(" << solution_args() << ", Output& y) const noexcept;\n";
    h << "  /// Effort and flow at each external port (components in port order).\n";
    h << "  void port_variables(" << solution_args() << ", Output& effort, Output& flow) const noexcept;\n";
    h << "  /// Power supplied to the model at each external port, W.\n";
    h << "  void port_powers(" << solution_args() << ", PortPowers& power) const noexcept;\n";
    h << "  /// Power dissipated in the resistors, W.\n";
    h << "  double dissipated_power(" << solution_args() << ") const noexcept;\n\n";
    h << " private:\n  Params p_;\n};\n\n}  // namespace " << o_.cpp_namespace << "\n\n";
    h << "/// The C table of this model (runtime/include/bondc/sim/model_abi.h).\n";
    h << "extern \"C\" const bondc_model_abi* " << abi_function_name(cls_) << "(void);\n";
    return h.str();
  }

  std::string robot_id(const equations::RobotTerms& r) const {
    return symbolic::identifier(g_.robots[std::size_t(r.robot)].name);
  }
  std::size_t dof(const equations::RobotTerms& r) const {
    return std::size_t(g_.elements[std::size_t(g_.robots[std::size_t(r.robot)].q_storage)].dim);
  }

  /// The robots' kinematics and dynamics (one namespace per robot, from
  /// bondc-robotgen's generator) and, per robot, the function that evaluates
  /// its terms of the equations from the state.
  std::string robots_code() {
    std::string out;
    for (const equations::RobotTerms& r : eq_.robots) {
      const ir::Robot& robot = g_.robots[std::size_t(r.robot)];
      std::string id = robot_id(r), ns = o_.cpp_namespace + "::" + cls_ + "_" + id;
      std::vector<std::string> frames;
      for (const auto& f : r.frames)
        if (std::find(frames.begin(), frames.end(), f.frame) == frames.end()) frames.push_back(f.frame);
      EmbeddedRobot embedded = embed_robot(robot, frames, ns);
      if (!embedded.error.empty()) {
        unbound_.push_back(embedded.error);
        continue;
      }
      out += embedded.code;
      std::string n = std::to_string(dof(r)), terms = "RobotTerms_" + id;
      std::ostringstream c;
      c << "namespace " << o_.cpp_namespace << " {\nnamespace {\n\n";
      c << "/// Robot " << robot.name << "'s terms of the port-Hamiltonian form at the state (q, p).\n";
      c << "struct " << terms << " {\n";
      c << "  Eigen::Matrix<double, " << n << ", 1> qd;     ///< dH/dp = M(q)^-1 p, the joint velocities\n";
      c << "  Eigen::Matrix<double, " << n << ", 1> dH_dq;  ///< dH/dq = g(q) - dT/dq at constant q'\n";
      c << "  double H = 0.0;                         ///< 1/2 p^T q' + U_g(q), J\n";
      for (const std::string& f : frames)
        c << "  Eigen::Matrix<double, 6, " << n << "> J_" << symbolic::identifier(f) << ";  ///< body Jacobian of frame "
          << f << "\n";
      c << "};\n\n";
      const bool reparametrised = !r.theta.empty();
      c << terms << " robot_terms_" << id << "(" << (reparametrised ? "" : "[[maybe_unused]] ") << "const " << cls_
        << "::Params& p_, const " << cls_ << "::State& x) noexcept {\n";
      c << "  namespace robot = " << ns << ";\n";
      if (!reparametrised) c << "  const robot::Vector q = x.segment<" << n << ">(" << r.q_state << ");\n";
      c << "  const robot::Vector p = x.segment<" << n << ">(" << r.p_state << ");\n";
      c << "  " << terms << " r;\n";
      if (!reparametrised) {
        c << "  const robot::Configuration q_config = robot::configuration(q);  // sin, cos once\n";
        c << "  r.qd = robot::mass_matrix(q_config).llt().solve(p);  // M(q) is symmetric positive definite\n";
        c << "  r.dH_dq = robot::gravity_torques(q_config) - robot::kinetic_energy_gradient(q_config, r.qd);\n";
        c << "  r.H = 0.5 * p.dot(r.qd) + robot::potential_energy(q_config);\n";
        for (const std::string& f : frames)
          c << "  r.J_" << symbolic::identifier(f) << " = robot::body_jacobian_" << symbolic::identifier(f)
            << "(q_config);\n";
      } else {
        // The URDF coordinates theta(q) and Phi = diag(dtheta/dq) (RobotTerms).
        c << "  robot::Vector theta, dtheta, ddtheta;\n";
        CppExprWriter w = writer("c");
        for (std::size_t k = 0; k < r.theta.size(); ++k) {
          w.assign("theta[" + std::to_string(k) + "]", r.theta[k]);
          w.assign("dtheta[" + std::to_string(k) + "]", r.dtheta[k]);
          w.assign("ddtheta[" + std::to_string(k) + "]", r.ddtheta[k]);
        }
        c << w.body("  ");
        for (const std::string& u : w.unbound()) unbound_.push_back(u);
        c << "  const robot::Configuration theta_config = robot::configuration(theta);  // sin, cos once\n";
        c << "  const robot::Matrix M = robot::mass_matrix(theta_config);\n";
        c << "  r.qd = (dtheta.asDiagonal() * M * dtheta.asDiagonal()).llt().solve(p);  // M_q = Phi M Phi\n";
        c << "  const robot::Vector theta_dot = dtheta.cwiseProduct(r.qd);\n";
        c << "  r.dH_dq = dtheta.cwiseProduct(robot::gravity_torques(theta_config) - "
             "robot::kinetic_energy_gradient(theta_config, theta_dot)) -\n"
             "           ddtheta.cwiseProduct(r.qd).cwiseProduct(M * theta_dot);\n";
        c << "  r.H = 0.5 * p.dot(r.qd) + robot::potential_energy(theta_config);\n";
        for (const std::string& f : frames)
          c << "  r.J_" << symbolic::identifier(f) << " = robot::body_jacobian_" << symbolic::identifier(f)
            << "(theta_config) * dtheta.asDiagonal();\n";
      }
      c << "  return r;\n}\n\n}  // namespace\n}  // namespace " << o_.cpp_namespace << "\n";
      out += c.str();
    }
    return out;
  }

  /// `body` with the robot terms it reads evaluated first.
  std::string with_robot_terms(const std::string& body) const {
    std::string prelude;
    for (const equations::RobotTerms& r : eq_.robots) {
      std::string id = robot_id(r);
      if (body.find("r_" + id + ".") != std::string::npos)
        prelude += "  const RobotTerms_" + id + " r_" + id + " = robot_terms_" + id + "(p_, x);\n";
    }
    return prelude + body;
  }

  std::string function(const std::string& signature, CppExprWriter& w) {
    std::string body = with_robot_terms(w.body("  "));
    for (const std::string& u : w.unbound()) unbound_.push_back(u);
    return signature + " {\n" + body + "}\n\n";
  }

  CppExprWriter writer(const std::string& temp_prefix = "t") {
    return CppExprWriter(
        [this](const GiNaC::symbol& s) {
          auto it = symbol_.find(s.get_name());
          return it == symbol_.end() ? std::string() : it->second;
        },
        temp_prefix);
  }

  std::string source() {
    std::ostringstream c;
    std::string q = cls_ + "::";
    c << banner() << "#include \"" << o_.stem << ".h\"\n\n#include <cmath>\n\n";
    if (!eq_.robots.empty()) c << "#include <Eigen/Cholesky>\n\n";
    c << "#include \"bondc/sim/model_abi_adapter.h\"\n" << robots_code() << "\n";
    c << "namespace " << o_.cpp_namespace << " {\n\n";
    c << q << "State " << q << "initial_state() noexcept {\n  State x;\n";
    for (std::size_t i = 0; i < states_.size(); ++i)
      c << "  x[" << i << "] = " << double_literal(states_[i].initial) << ";\n";
    c << "  return x;\n}\n\n";
    {
      CppExprWriter w = writer();
      // The tanks' energy is part of the total: it is what they can still pay.
      GiNaC::ex total = eq_.H;
      for (const equations::Tank& tk : eq_.tanks) total += GiNaC::numeric(1, 2) * GiNaC::pow(tk.x, 2);
      w.ret(total);
      c << function("double " + q + "hamiltonian([[maybe_unused]] double t, [[maybe_unused]] const State& x, "
                    "[[maybe_unused]] const Input& u) const noexcept", w);
    }
    std::string args = maybe_unused(solution_args());
    if (dae()) {
      CppExprWriter w = writer();
      std::size_t torn = eq_.w.size(), dep = 0;
      for (std::size_t i = 0; i < eq_.states.size(); ++i) {
        const auto& s = eq_.states[i];
        std::string row = "res[" + std::to_string(i) + "]";
        // Residual order of Equations: one per w first, then one per dependent state.
        if (s.independent)
          w.assign(row, s.xdot - eq_.xdot[i]);
        else
          w.assign(row, eq_.residuals[torn + dep++]);
      }
      for (std::size_t j = 0; j < torn; ++j) w.assign("res[" + std::to_string(eq_.states.size() + j) + "]", eq_.residuals[j]);
      c << function("void " + q + "residual(" + args + ", Residual& res) const noexcept", w);
    } else {
      // The co-energies dH/dx first, then x' through the interconnection (2).
      CppExprWriter coenergy = writer("h");
      for (const auto& st : eq_.states) {
        if (g_.elements[std::size_t(st.element)].robot >= 0) continue;  // from robot_terms_<id>()
        std::string name = sym_name(st.z);
        symbol_[name] = name;
        coenergy.assign("[[maybe_unused]] const double " + name, st.dH);
      }
      CppExprWriter w = writer();
      for (std::size_t i = 0; i < eq_.states.size(); ++i)
        w.assign("xdot[" + std::to_string(i) + "]", eq_.xdot_of_coenergy[i]);
      std::string body = with_robot_terms(coenergy.body("  ") + w.body("  ") + tanks_body(false));
      for (const auto* u : {&coenergy.unbound(), &w.unbound()})
        for (const std::string& name : *u) unbound_.push_back(name);
      c << "void " + q + "derivatives(" + args + ", State& xdot) const noexcept {\n" + body + "}\n\n";
    }
    {
      CppExprWriter w = writer();
      std::size_t k = 0;
      for (const auto& p : eq_.ports)
        for (const ex& y : p.y) w.assign("y[" + std::to_string(k++) + "]", y);
      c << function("void " + q + "outputs(" + args + ", [[maybe_unused]] Output& y) const noexcept", w);
    }
    {
      CppExprWriter w = writer();
      std::size_t k = 0;
      for (const auto& p : eq_.ports)
        for (std::size_t j = 0; j < p.y.size(); ++j, ++k) {
          w.assign("effort[" + std::to_string(k) + "]", p.effort_in ? p.value[j] : p.y[j]);
          w.assign("flow[" + std::to_string(k) + "]", p.effort_in ? p.y[j] : p.value[j]);
        }
      c << function("void " + q + "port_variables(" + args +
                        ", [[maybe_unused]] Output& effort, [[maybe_unused]] Output& flow) const noexcept",
                    w);
    }
    {
      CppExprWriter w = writer();
      for (std::size_t k = 0; k < eq_.ports.size(); ++k) w.assign("power[" + std::to_string(k) + "]", eq_.ports[k].power);
      c << function("void " + q + "port_powers(" + args + ", [[maybe_unused]] PortPowers& power) const noexcept", w);
    }
    {
      CppExprWriter w = writer();
      w.assign("double dissipated", eq_.dissipated_power);
      c << "double " + q + "dissipated_power(" + args + ") const noexcept {\n" + with_robot_terms(w.body("  ")) + tanks_body(true) +
               "  return dissipated;\n}\n\n";
      for (const std::string& name : w.unbound()) unbound_.push_back(name);
    }
    c << "}  // namespace " << o_.cpp_namespace << "\n\n";
    c << abi();
    return c.str();
  }

  /// The tanks' part of derivatives() (their rates) or of
  /// dissipated_power() (what a full tank does not absorb), as described at
  /// equations::Tank.
  std::string tanks_body(bool dissipation) {
    std::string out;
    for (std::size_t k = 0; k < eq_.tanks.size(); ++k) {
      const equations::Tank& tk = eq_.tanks[k];
      std::string id = symbolic::identifier(tk.name);
      std::string xt = symbol_.at(sym_name(tk.x)), tau = symbol_.at(sym_name(tk.tau));
      CppExprWriter w = writer(id + "_t");
      w.assign("const double " + id + "_P_mod", tk.P_mod);
      out += "  // Energy tank " + tk.name + ": the guarded storage's modulation power P_mod is paid from\n"
             "  // (or returned to) the tank; below T_min it suspends the modulation, above T_max it\n"
             "  // stops absorbing.\n";
      out += w.body("  ");
      for (const std::string& name : w.unbound()) unbound_.push_back(name);
      out += "  const double " + id + "_T = 0.5 * " + xt + " * " + xt + ";\n";
      out += "  const bool " + id + "_full = " + id + "_T >= " + double_literal(tk.T_max) + " && " + id + "_P_mod < 0.0;\n";
      if (dissipation) {
        out += "  if (" + id + "_full) dissipated -= " + id + "_P_mod;\n";
        continue;
      }
      std::string rate = "xdot[" + tau.substr(2);  // x[i] -> xdot[i]
      std::string xrate = "xdot[" + xt.substr(2);
      // s ramps from 1 at 2 T_min down to 0 at T_min while the modulation
      // draws on the tank: a continuous right-hand side, so the solver keeps
      // T >= T_min instead of stepping across a switch.
      out += "  const double " + id + "_s = " + id + "_P_mod > 0.0 ? std::fmin(1.0, std::fmax(0.0, (" + id + "_T - " +
             double_literal(tk.T_min) + ") / " + double_literal(tk.T_min) + ")) : 1.0;\n";
      out += "  " + rate + " = " + id + "_s;\n";
      out += "  " + xrate + " = " + id + "_full || !(" + xt + " > 0.0) ? 0.0 : -" + id + "_s * " + id + "_P_mod / " +
             xt + ";\n";
    }
    return out;
  }

  static std::string maybe_unused(const std::string& args) {
    std::string out, item;
    std::istringstream in(args);
    std::string sep;
    while (std::getline(in, item, ',')) {
      std::size_t b = item.find_first_not_of(' ');
      out += sep + "[[maybe_unused]] " + item.substr(b);
      sep = ", ";
    }
    return out;
  }

  std::string abi() const {
    std::ostringstream a;
    std::string ns = o_.cpp_namespace + "::" + cls_;
    std::vector<std::string> state_names, state_units, port_names, param_names;
    for (const auto& st : states_) {
      state_names.push_back(st.name);
      state_units.push_back(st.unit);
    }
    for (const auto& p : eq_.ports) port_names.push_back(p.name);
    for (const ir::Param& p : g_.params) param_names.push_back(symbolic::identifier(p.name));
    a << "namespace {\n\nusing Model = " << ns << ";\n\n";
    a << "Model::Params params_from(const double* a) noexcept {\n  Model::Params p;\n";
    for (std::size_t i = 0; i < g_.params.size(); ++i)
      a << "  p." << param_names[i] << " = a[" << i << "];\n";
    a << (g_.params.empty() ? "  (void)a;\n" : "") << "  return p;\n}\n\n";
    a << "using Abi = bondc::sim::AbiAdapter<Model, params_from>;\n\n";
    auto array = [&](const char* type, const std::string& name, const std::vector<std::string>& items) {
      if (items.empty()) return std::string();
      std::string s = "const " + std::string(type) + " " + name + "[] = {";
      for (std::size_t i = 0; i < items.size(); ++i) s += (i ? ", " : "") + items[i];
      return s + "};\n";
    };
    auto strings = [&](const std::string& name, const std::vector<std::string>& items) {
      if (items.empty()) return std::string();
      return "const char* const " + name + "[] = " + quoted_list(items) + ";\n";
    };
    std::vector<std::string> independent, initial, defaults, differential;
    for (const auto& st : states_) {
      independent.push_back(st.independent ? "1" : "0");
      initial.push_back(double_literal(st.initial));
      // Dependent states are fixed by constraints: algebraic for IDA.
      differential.push_back(st.independent ? "1" : "0");
    }
    for (std::size_t j = 0; j < eq_.w.size(); ++j) differential.push_back("0");
    for (const ir::Param& p : g_.params) defaults.push_back(double_literal(p.value));
    a << strings("kStateNames", state_names) << strings("kStateUnits", state_units)
      << array("int", "kIndependent", independent) << array("double", "kInitial", initial)
      << strings("kInputNames", input_names_) << strings("kPortNames", port_names)
      << strings("kOutputNames", outputs_) << strings("kParamNames", param_names)
      << array("double", "kParamDefaults", defaults) << array("int", "kDifferential", differential);
    auto ptr = [](const std::vector<std::string>& v, const char* name) {
      return v.empty() ? std::string("nullptr") : std::string(name);
    };
    a << "\nconst bondc_model_abi kAbi = Abi::table(\n"
      << "    \"" << g_.model << "\", " << g_.params.size() << ", " << ptr(state_names, "kStateNames") << ", "
      << ptr(state_names, "kStateUnits") << ", " << ptr(state_names, "kIndependent") << ",\n    "
      << ptr(state_names, "kInitial") << ", " << ptr(input_names_, "kInputNames") << ", "
      << ptr(port_names, "kPortNames") << ", " << ptr(outputs_, "kOutputNames") << ",\n    "
      << ptr(param_names, "kParamNames") << ", " << ptr(param_names, "kParamDefaults") << ", "
      << ptr(differential, "kDifferential") << ");\n\n";
    a << "}  // namespace\n\n";
    a << "extern \"C\" const bondc_model_abi* " << abi_function_name(cls_) << "(void) { return &kAbi; }\n";
    return a.str();
  }

  const ir::Graph& g_;
  const Equations& eq_;
  const ModelCodegenOptions& o_;
  std::string cls_;
  std::map<std::string, std::string> symbol_;  // symbol name -> C++ text
  struct GeneratedState {
    std::string name, unit;
    double initial;
    bool independent;
    std::string note;  ///< for the header's state list
  };
  std::vector<GeneratedState> states_;  // storage states, then (tau, x_t) per tank
  std::vector<std::string> inputs_, input_names_, outputs_;
  std::vector<std::string> unbound_;
};

}  // namespace

std::string abi_function_name(const std::string& class_name) { return "bondc_model_" + class_name; }

GeneratedModel generate_model(const ir::Graph& graph, const equations::Equations& eq,
                              const ModelCodegenOptions& options) {
  return Generator(graph, eq, options).run();
}

}  // namespace bondc::codegen
