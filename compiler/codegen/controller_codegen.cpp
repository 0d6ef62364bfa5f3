#include "codegen/controller_codegen.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "bondc/robot/codegen.h"
#include "bondc/robot/robot_model.h"
#include "bondc/spatial/se3.h"
#include "codegen/cpp_expr_writer.h"
#include "codegen/params_struct.h"
#include "codegen/kernel_files.h"
#include "codegen/shared_robot.h"
#include "symbolic/symbols.h"

namespace bondc::codegen {
namespace {

using GiNaC::ex;
using equations::ControllerTerms;
using equations::Equations;

std::string sym_name(const ex& e) { return GiNaC::ex_to<GiNaC::symbol>(e).get_name(); }

class Generator {
 public:
  Generator(const ir::Graph& g, const Equations& eq, const ControllerCodegenOptions& o) : g_(g), eq_(eq), o_(o) {
    cls_ = symbolic::identifier(g.model);
  }

  GeneratedController run() {
    GeneratedController out;
    out.error = unsupported();
    if (!out.error.empty()) return out;
    const equations::RobotTerms& r = eq_.robots.front();
    robot_ = &g_.robots[std::size_t(r.robot)];
    n_ = std::size_t(g_.elements[std::size_t(robot_->q_storage)].dim);
    shared_ = shared_robot(*robot_->model);
    if (!shared_.error.empty()) {
      out.error = shared_.error;
      return out;
    }
    bind_symbols(r);
    std::string step = step_body(r);
    if (!unbound_.empty()) {
      out.error = "internal: no C++ name for '" + unbound_.front() + "'";
      return out;
    }
    out.class_name = cls_;
    out.qualified_name = o_.cpp_namespace + "::" + cls_;
    out.robot_namespace = robot_ns();
    out.robot_header = shared_.header_name;
    for (const auto& field : telemetry_fields()) out.telemetry_names.push_back(field.first);
    out.header = header();
    out.source = source(step);
    out.shared_files = shared_.files;
    if (uses_kernels()) {
      std::vector<GeneratedFile> kernels = kernel_files(n_);
      out.shared_files.insert(out.shared_files.end(), kernels.begin(), kernels.end());
    }
    return out;
  }

 private:
  // What this version does not generate, as the message for the user.
  std::string unsupported() const {
    if (eq_.robots.size() != 1) return "a controller model controls exactly one robot; this one has " +
                                       std::to_string(eq_.robots.size());
    if (eq_.is_dae()) return "a controller must be an explicit model: " + eq_.residual_reasons.front();
    for (const equations::StateVar& s : eq_.states) {
      const ir::Element& el = g_.elements[std::size_t(s.element)];
      if (el.robot < 0)
        return "the controller has a state of its own ('" + el.name +
               "'); this version generates controllers whose storage is a function of the robot's configuration "
               "(CartesianSpring, GravityCompensation)";
    }
    if (!eq_.tanks.empty()) return "energy tanks in a controller are not supported by this version";
    if (!g_.inputs.empty()) return "a controller reads only t, q and q'; input '" + g_.inputs.front().name + "' has no value";
    for (const ir::Element& el : g_.elements)
      if (el.kind == ir::ElementKind::kPort) return "a controller has no ports besides its robot ('" + el.name + "')";
    for (const equations::ResistorPort& rp : eq_.resistors)
      if (rp.torn) return "resistor '" + g_.elements[std::size_t(rp.element)].name + "' closes an algebraic loop";
    // step() declares these itself (its arguments, the model terms, the
    // namespaces it names): a controller element or guard spelled the same,
    // which step() declares under its own name, would be declared a second
    // time, and the generated code would not compile.
    static const std::set<std::string, std::less<>> kStepNames = {
        "t", "q", "qd", "tau", "telemetry", "tm", "robot", "control", "spatial", "std", "Eigen", "flags",
        "q_config", "gravity", "M", "M_inv", "period", "dissipated", "t_eff"};
    const auto clash = [&](const std::string& name) -> std::string {
      const std::string spelled = symbolic::identifier(name);
      if (!kStepNames.count(spelled)) return {};
      return "'" + name + "' is spelled '" + spelled +
             "' in C++, a name the generated step() declares itself; rename it";
    };
    for (const ir::Element& el : g_.elements)
      if (el.controller != ir::ControllerKind::kNone && el.controller != ir::ControllerKind::kGravityCompensation &&
          el.controller != ir::ControllerKind::kJointSpring)  // these two declare only NAME_... names
        if (std::string why = clash(el.name); !why.empty()) return "element " + why;
    for (const ir::Guard& gu : g_.guards)
      if (std::string why = clash(gu.name); !why.empty()) return "guard " + why;
    return {};
  }

  std::string id(int element) const { return symbolic::identifier(g_.elements[std::size_t(element)].name); }
  std::string frame_id(int frame_element) const {
    return symbolic::identifier(g_.elements[std::size_t(frame_element)].robot_frame);
  }

  // The C++ spelling of every symbol step() reads.
  void bind_symbols(const equations::RobotTerms& r) {
    for (const ir::Param& p : g_.params) symbol_[symbolic::identifier(p.name)] = "p_." + symbolic::identifier(p.name);
    for (const ControllerTerms& c : eq_.controllers)
      if (c.kind == ir::ControllerKind::kEnergyBudget) budget_ = &c;
    // Under an energy budget the trajectories run on its effective time
    // (eq. 4.11), the potentials are scaled by kappa and the dampers by
    // sqrt(kappa) (eq. 4.14).
    symbol_["t"] = budget_ ? "t_eff" : "t";
    const std::string kappa = budget_ ? "(" + id(budget_->element) + ".kappa * " : "";
    const std::string sqrt_kappa = budget_ ? "(" + id(budget_->element) + "_sqrt_kappa * " : "";
    const std::string close = budget_ ? ")" : "";
    for (std::size_t k = 0; k < n_; ++k) {
      symbol_[sym_name(eq_.states[std::size_t(r.q_state) + k].x)] = "q[" + std::to_string(k) + "]";
      symbol_[sym_name(eq_.states[std::size_t(r.p_state) + k].z)] = "qd[" + std::to_string(k) + "]";
    }
    for (const auto& f : r.frames) {
      // Two ports of one frame (one on projected torques) share its kinematics.
      if (std::find(frames_.begin(), frames_.end(), f.frame) == frames_.end()) frames_.push_back(f.frame);
      for (unsigned row = 0; row < f.J.rows(); ++row)
        for (unsigned col = 0; col < f.J.cols(); ++col)
          symbol_[sym_name(f.J(row, col))] =
              "J_" + symbolic::identifier(f.frame) + "(" + std::to_string(row) + ", " + std::to_string(col) + ")";
    }
    for (const ControllerTerms& c : eq_.controllers) {
      const bool potential =
          c.kind == ir::ControllerKind::kCartesianSpring || c.kind == ir::ControllerKind::kJointSpring;
      for (std::size_t k = 0; k < c.effort.size(); ++k)
        symbol_[sym_name(c.effort[k])] = (potential ? kappa : "") + id(c.element) + "_e[" + std::to_string(k) + "]" +
                                         (potential ? close : "");
      if (ir::is_controller_mtf(c.kind)) {
        const std::string modulus = c.kind == ir::ControllerKind::kNullspaceProjection ? ".N_tau(" : "_modulus(";
        for (unsigned row = 0; row < c.N.rows(); ++row)
          for (unsigned col = 0; col < c.N.cols(); ++col)
            symbol_[sym_name(c.N(row, col))] =
                id(c.element) + modulus + std::to_string(row) + ", " + std::to_string(col) + ")";
      }
      if (c.kind != ir::ControllerKind::kCartesianDamper && c.kind != ir::ControllerKind::kNullspaceDamper) continue;
      const std::string B = c.kind == ir::ControllerKind::kCartesianDamper ? ".B(" : ".B_ns(";
      for (unsigned row = 0; row < c.B.rows(); ++row)
        for (unsigned col = 0; col < c.B.cols(); ++col)
          symbol_[sym_name(c.B(row, col))] =
              sqrt_kappa + id(c.element) + B + std::to_string(row) + ", " + std::to_string(col) + ")" + close;
    }
    for (const equations::Assignment& a : eq_.program) symbol_[sym_name(a.target)] = sym_name(a.target);
  }

  std::string spell(const GiNaC::symbol& s) {
    auto it = symbol_.find(s.get_name());
    if (it != symbol_.end()) return it->second;
    unbound_.push_back(s.get_name());
    return {};
  }

  // `const double name = value;` lines for values that read t and parameters.
  std::string scalars(const std::vector<std::pair<std::string, ex>>& values, const std::string& indent) {
    std::string out;
    for (const auto& [name, value] : values) {
      CppExprWriter w([this](const GiNaC::symbol& s) { return spell(s); }, name + "_t");
      w.assign("const double " + name, value);
      out += w.body(indent);
    }
    return out;
  }

  // `const Eigen::Vector3d name(a, b, c);`, with the components computed
  // first when they need temporaries.
  std::string vector3(const std::vector<ex>& v, const std::string& name, const std::string& indent) {
    std::vector<std::string> parts;
    for (std::size_t k = 0; k < 3; ++k) {
      CppExprWriter w([this](const GiNaC::symbol& s) { return spell(s); }, name + "_" + std::to_string(k) + "_t");
      w.ret(v[k]);
      std::string body = w.body("");
      if (std::count(body.begin(), body.end(), '\n') != 1) {
        std::vector<std::pair<std::string, ex>> values;
        for (std::size_t j = 0; j < 3; ++j) values.emplace_back(name + "_" + std::to_string(j), v[j]);
        return scalars(values, indent) + indent + "const Eigen::Vector3d " + name + "(" + name + "_0, " + name +
               "_1, " + name + "_2);\n";
      }
      parts.push_back(body.substr(7, body.size() - 9));  // "return X;\n" -> X
    }
    return indent + "const Eigen::Vector3d " + name + "(" + parts[0] + ", " + parts[1] + ", " + parts[2] + ");\n";
  }

  // `const robot::Vector name;` filled component by component.
  std::string vector_n(const std::vector<ex>& v, const std::string& name, const std::string& indent) {
    CppExprWriter w([this](const GiNaC::symbol& s) { return spell(s); }, name + "_t");
    for (std::size_t k = 0; k < v.size(); ++k) w.assign(name + "[" + std::to_string(k) + "]", v[k]);
    return indent + "robot::Vector " + name + ";\n" + w.body(indent);
  }

  const ControllerTerms& spring_of(const ControllerTerms& damper) const {
    return eq_.controllers[std::size_t(damper.spring)];
  }

  // The rows of a spring's task: those its stiffness acts on (a stiffness
  // field of literal zeros leaves its three rows out).
  static const char* task_rows(const ControllerTerms& spring) {
    const bool p = spring.acts("K_p"), r = spring.acts("K_eps");
    return p && r ? "kBoth" : r ? "kRotation" : "kTranslation";
  }

  const std::vector<ex>& field_or_zeros(const ControllerTerms& t, const char* name) const {
    static const std::vector<ex> zeros(3, ex(0));
    const std::vector<ex>* v = t.field(name);
    return v ? *v : zeros;
  }

  // A spring's equilibrium and nominal stiffness; an unshaped spring
  // applies it as it is (<e>_Kp, <e>_Keps).
  std::string spring_setup(const ControllerTerms& t) {
    std::ostringstream c;
    const std::string e = id(t.element);
    const ir::Element& el = g_.elements[std::size_t(t.element)];
    c << "  // CartesianSpring " << el.name << " on " << g_.elements[std::size_t(t.frame)].robot_frame
      << ": U = 1/2 dp^T K_p dp + 2 eps^T K_eps eps (eq. 3.8), wrench eqs. (D.7), (D.14).\n";
    c << vector3(field_or_zeros(t, "position"), e + "_position", "  ");
    const std::vector<ex>& rpy = field_or_zeros(t, "orientation");
    const bool constant_rotation = std::all_of(rpy.begin(), rpy.end(), [](const ex& v) { return GiNaC::is_a<GiNaC::numeric>(v); });
    if (!constant_rotation) c << vector3(rpy, e + "_orientation", "  ");
    c << vector3(field_or_zeros(t, "K_p"), e + "_K_p", "  ");
    c << vector3(field_or_zeros(t, "K_eps"), e + "_K_eps", "  ");
    if (constant_rotation) {
      // The same rotation from_xyz_rpy() gives, evaluated here: no sine or
      // cosine per step for an orientation that does not change.
      const Eigen::Vector3d angles(GiNaC::ex_to<GiNaC::numeric>(rpy[0]).to_double(),
                                   GiNaC::ex_to<GiNaC::numeric>(rpy[1]).to_double(),
                                   GiNaC::ex_to<GiNaC::numeric>(rpy[2]).to_double());
      const Eigen::Matrix3d R = spatial::SE3::from_xyz_rpy(Eigen::Vector3d::Zero(), angles).R;
      c << "  // Its orientation, rpy (" << double_literal(angles[0]) << ", " << double_literal(angles[1]) << ", "
        << double_literal(angles[2]) << ") rad, as a rotation matrix.\n";
      c << "  spatial::SE3 " << e << "_equilibrium;\n";
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
          c << "  " << e << "_equilibrium.R(" << r << ", " << k << ") = " << double_literal(R(r, k)) << ";\n";
      c << "  " << e << "_equilibrium.p = " << e << "_position;\n";
    } else {
      c << "  const spatial::SE3 " << e << "_equilibrium = spatial::SE3::from_xyz_rpy(" << e << "_position, " << e
        << "_orientation);\n";
    }
    if (t.shaped_under < 0)
      c << "  const Eigen::Matrix3d " << e << "_Kp(" << e << "_K_p.asDiagonal());\n"
        << "  const Eigen::Matrix3d " << e << "_Keps(" << e << "_K_eps.asDiagonal());\n";
    return c.str();
  }

  // A spring's wrench with the stiffness it applies.
  std::string spring_wrench(const ControllerTerms& t) {
    std::ostringstream c;
    const std::string e = id(t.element), f = frame_id(t.frame);
    c << "  const control::CartesianImpedance " << e << " = control::cartesian_impedance(X_" << f << ", " << e
      << "_equilibrium, " << e << "_Kp, " << e << "_Keps);\n";
    c << "  // Its effort: the wrench the robot exerts on it, -F^imp.\n";
    c << "  const Eigen::Matrix<double, 6, 1> " << e << "_e = " << (t.sign > 0 ? "-" : "") << e
      << ".wrench.vector();\n";
    c << "  flags |= " << e << ".flags;\n";
    if (t.moving) {
      // dU/dt at fixed q: F^imp.f . (b_R_0 p_e'), the reference's supply.
      std::vector<ex> rate;
      for (const ex& x : field_or_zeros(t, "position")) rate.push_back(x.diff(GiNaC::ex_to<GiNaC::symbol>(time())));
      c << vector3(rate, e + "_velocity", "  ");
      c << "  const double " << e << "_reference_power = " << e << ".wrench.f.dot(X_" << f << ".R.transpose() * "
        << e << "_velocity);\n";
    }
    springs_.push_back(&t);
    return c.str();
  }

  // One subsystem of impedance shaping: a shaped spring's translational or
  // rotational stiffness.
  struct Subsystem {
    const ControllerTerms* spring;
    bool rotational;
  };

  // Impedance shaping (sec. 3.4): per priority chain the consistent task
  // hierarchy (eqs. 3.43-3.45), per shaped spring its candidate stiffness
  // (CTM, eqs. 3.21-3.25; CTI, eqs. 3.28-3.32), then each guard's cycle
  // (sec. 3.4.6), which defines the stiffness the spring applies.
  std::string shaping() {
    std::ostringstream c;
    std::vector<const ControllerTerms*> heads;
    for (const ControllerTerms& t : eq_.controllers)
      if (t.shaped_under >= 0 && eq_.controllers[std::size_t(t.shaped_under)].shaped_under < 0 &&
          std::find(heads.begin(), heads.end(), &eq_.controllers[std::size_t(t.shaped_under)]) == heads.end())
        heads.push_back(&eq_.controllers[std::size_t(t.shaped_under)]);
    if (heads.empty()) return {};
    needs_mass_ = needs_shaping_ = true;
    const std::string n = std::to_string(n_);
    std::vector<Subsystem> unguarded;
    for (const ControllerTerms* head : heads) {
      // The chain below `head`, in priority order.
      std::vector<const ControllerTerms*> chain = {head};
      for (bool more = true; more;) {
        more = false;
        for (const ControllerTerms& t : eq_.controllers)
          if (t.shaped_under == int(chain.back() - eq_.controllers.data())) {
            chain.push_back(&t);
            more = true;
            break;
          }
      }
      const std::string h = id(head->element) + "_hierarchy";
      c << "  // Impedance shaping, tasks in priority order:";
      for (const ControllerTerms* t : chain) c << " " << g_.elements[std::size_t(t->element)].name;
      c << ". Consistent Jacobians and mobilities, eqs. (3.43)-(3.45).\n";
      c << "  control::ConsistentTaskHierarchy<" << n << "> " << h << "(M_inv);\n";
      for (const ControllerTerms* t : chain) {
        const std::string e = id(t->element);
        c << "  const control::ConsistentTask<" << n << "> " << e << "_task = " << h << ".add(J_" << frame_id(t->frame)
          << ", control::TaskRows::" << task_rows(*t) << ");\n";
        tasks_.push_back(t);
        c << "  flags |= " << e << "_task.flags;\n";
        if (t == head) continue;
        c << candidate_stiffness(*t);
        if (t->guard >= 0)
          c << "  const control::SpringDisplacement " << e << "_displacement = control::spring_displacement(X_"
            << frame_id(t->frame) << ", " << e << "_equilibrium);\n";
        for (bool rotational : {false, true}) {
          if (!t->acts(rotational ? "K_eps" : "K_p")) continue;
          if (t->guard < 0) unguarded.push_back({t, rotational});
          else guarded_[t->guard].push_back({t, rotational});
        }
        shaped_.push_back(t);
      }
    }
    for (const Subsystem& s : unguarded) {
      const std::string e = id(s.spring->element);
      c << "  // " << g_.elements[std::size_t(s.spring->element)].name << " applies its candidate: no guard (bondc passivity: not-proved).\n";
      c << "  const Eigen::Matrix3d " << e << (s.rotational ? "_Keps = " : "_Kp = ") << e
        << (s.rotational ? "_cti" : "_ctm") << ".K_scaled;\n";
    }
    for (const ControllerTerms* t : shaped_)
      for (bool rotational : {false, true})
        if (!t->acts(rotational ? "K_eps" : "K_p"))
          c << "  const Eigen::Matrix3d " << id(t->element) << (rotational ? "_Keps" : "_Kp") << " = Eigen::Matrix3d::Zero();\n";
    for (const auto& [guard, subsystems] : guarded_) c << guard_cycle(guard, subsystems);
    return c.str();
  }

  // The name of frame `frame`'s mobility J_b M^-1 J_b^T, written to `c` at
  // its first use: the dampers and decouplings of one frame share it.
  std::string mobility(int frame, std::ostringstream& c) {
    const std::string f = frame_id(frame), name = "lambda_inv_" + f;
    if (mobilities_.insert(f).second)
      c << "  const Eigen::Matrix<double, 6, 6> " << name << " = J_" << f << " * M_inv * J_" << f << ".transpose();\n";
    return name;
  }

  // The scaled stiffness a shaped spring asks for this cycle.
  std::string candidate_stiffness(const ControllerTerms& t) {
    std::ostringstream c;
    const std::string e = id(t.element);
    auto scalar = [&](const char* name, const std::string& fallback) {
      if (const std::vector<ex>* v = t.field(name)) {
        c << scalars({{e + "_" + name, v->front()}}, "  ");
        return e + "_" + name;
      }
      return fallback;
    };
    if (t.acts("K_p")) {
      double robot_mass = 0.0;  // the moving bodies of the URDF
      for (const robot::Joint& j : robot_->model->joints()) robot_mass += j.inertia.mass;
      const std::string mass = scalar("robot_mass", double_literal(robot_mass));
      const std::string a = scalar("mass_ratio", "control::kDefaultMassRatio");
      c << "  // Constrained task masses along the principal directions of Lambda_p^{ic}(q)^-1 and the scaling\n"
           "  // gamma_j = min(1, a m_rob / m_j) of the translational stiffness, eqs. (3.21)-(3.25).\n";
      c << "  const control::PrincipalStiffnessScaling " << e << "_ctm = control::constrained_task_mass(" << e
        << "_task.lambda_c_inv.topLeftCorner<3, 3>(), " << e << "_task.lambda_inv.topLeftCorner<3, 3>(), Eigen::Matrix3d("
        << e << "_K_p.asDiagonal()), " << mass << ", " << a << ");\n";
      c << "  flags |= " << e << "_ctm.flags;\n";
    }
    if (t.acts("K_eps")) {
      const std::string b = scalar("eccentricity", "control::kDefaultEccentricity");
      c << "  // Constrained task inertias about the principal directions of Lambda_eps^{ic}(q)^-1 and the scaling\n"
           "  // mu_r = min(1, b I_min / I_r) of the rotational stiffness, eqs. (3.28)-(3.32).\n";
      c << "  const control::PrincipalStiffnessScaling " << e << "_cti = control::constrained_task_inertia(" << e
        << "_task.lambda_c_inv.bottomRightCorner<3, 3>(), " << e
        << "_task.lambda_inv.bottomRightCorner<3, 3>(), Eigen::Matrix3d(" << e << "_K_eps.asDiagonal()), " << b
        << ");\n";
      c << "  flags |= " << e << "_cti.flags;\n";
    }
    return c.str();
  }

  // One cycle of a guard over its subsystems (priority order): the check of
  // fig. 3.8, or the same admission paid from an energy tank.
  std::string guard_cycle(int guard, const std::vector<Subsystem>& subsystems) {
    std::ostringstream c;
    const ir::Guard& g = g_.guards[std::size_t(guard)];
    const std::string gid = symbolic::identifier(g.name), S = std::to_string(subsystems.size());
    const bool tank = g.kind == ir::GuardKind::kTank;
    std::string kinds, candidates, displacements, zeros;
    for (const Subsystem& s : subsystems) {
      const std::string e = id(s.spring->element), sep = kinds.empty() ? "" : ", ";
      kinds += sep + (s.rotational ? "control::SpringKind::kRotational" : "control::SpringKind::kTranslational");
      candidates += sep + e + (s.rotational ? "_cti" : "_ctm") + ".K_scaled";
      displacements += sep + e + (s.rotational ? "_displacement.b_Q_e.xyz" : "_displacement.dp");
      zeros += sep + "Eigen::Matrix3d::Zero()";
    }
    std::ostringstream member;
    const std::string type = std::string(tank ? "control::TankGuardedStiffness<" : "control::HierarchicalPassivityCheck<") + S + ">";
    if (tank)
      member << "  " << type << " " << gid << "_{{" << kinds << "}, {" << zeros << "}, control::EnergyTank("
             << double_literal(g.x0 * g.x0 / 2) << ", {" << double_literal(g.T_min) << ", " << double_literal(g.T_max)
             << "})};\n";
    else
      member << "  " << type << " " << gid << "_{{" << kinds << "}, {" << zeros << "}, " << double_literal(g.budget_max)
             << "};\n";
    members_ += member.str();
    c << "  // " << (tank ? "Energy tank " : "Hierarchical passivity check ") << g.name
      << (tank ? ": the shaping's stiffness increases paid from the tank, the lowest priority held back first.\n"
               : ": stiffness increases admitted while the dampers' dissipation covers them, the lowest\n"
                 "  // priority held back first (sec. 3.4.6, fig. 3.8).\n");
    c << "  const std::array<Eigen::Matrix3d, " << S << "> " << gid << "_candidates = {" << candidates << "};\n";
    c << "  if (!started_) {\n"
         "    // The controller starts with the stiffness it first asks for: nothing to pay.\n";
    if (tank)
      c << "    " << gid << "_ = " << type << "({" << kinds << "}, " << gid << "_candidates, " << gid << "_.tank());\n";
    else
      c << "    " << gid << "_ = " << type << "({" << kinds << "}, " << gid << "_candidates, " << double_literal(g.budget_max)
        << ");\n";
    c << "  }\n";
    c << "  const control::PassivityCheckStep<" << S << "> " << gid << " = " << gid << "_.step(" << gid
      << "_candidates, {" << displacements << "}, dissipated);\n";
    c << "  flags |= " << gid << ".flags;\n";
    for (std::size_t k = 0; k < subsystems.size(); ++k)
      c << "  const Eigen::Matrix3d& " << id(subsystems[k].spring->element) << (subsystems[k].rotational ? "_Keps" : "_Kp")
        << " = " << gid << "_.stiffness(" << k << ");\n";
    guards_.push_back({guard, tank});
    return c.str();
  }

  // The controller elements' kernels, in model order: springs first (the
  // shaped ones with their guards between their set-up and their wrench),
  // then the rest, with dampers and projections after the springs they name
  // and nullspace dampers after every Cartesian damper.
  std::string kernels() {
    std::ostringstream c;
    std::vector<const ControllerTerms*> order;
    for (const ControllerTerms& t : eq_.controllers) order.push_back(&t);
    auto rank = [](const ControllerTerms* t) {
      return t->kind == ir::ControllerKind::kNullspaceDamper ? 2 : t->spring >= 0 ? 1 : 0;
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](const ControllerTerms* a, const ControllerTerms* b) { return rank(a) < rank(b); });
    for (const ControllerTerms* t : order)
      if (t->kind == ir::ControllerKind::kCartesianSpring) c << spring_setup(*t);
    c << shaping();
    for (const ControllerTerms* t : order)
      if (t->kind == ir::ControllerKind::kCartesianSpring) c << spring_wrench(*t);
    for (const ControllerTerms* t : order) {
      const std::string e = id(t->element), sign = t->sign > 0 ? "" : "-";
      const ir::Element& el = g_.elements[std::size_t(t->element)];
      switch (t->kind) {
        case ir::ControllerKind::kCartesianSpring:
        case ir::ControllerKind::kEnergyBudget: break;
        case ir::ControllerKind::kCartesianDamper: {
          const ControllerTerms& s = spring_of(*t);
          const std::string se = id(s.element);
          c << "  // CartesianDamper " << el.name << " for " << g_.elements[std::size_t(s.element)].name
            << ": B from eqs. (3.34)-(3.35), Lambda^-1 = J_b M^-1 J_b^T.\n";
          c << "  control::CartesianDampingParams " << e << "_design;\n";
          for (const char* z : {"zeta_p", "zeta_eps"})
            if (t->field(z)) c << vector3(*t->field(z), e + "_" + z, "  ") << "  " << e << "_design." << z << " = " << e << "_" << z << ";\n";
          for (const char* m : {"max_mass", "max_inertia"})
            if (t->field(m)) {
              c << scalars({{e + "_" + m, t->field(m)->front()}}, "  ");
              c << "  " << e << "_design." << m << " = " << e << "_" << m << ";\n";
            }
          // A task of a shaping hierarchy has its Lambda^-1 already (ConsistentTask::lambda_inv), and a
          // shaped one the decompositions of its blocks (the scalings' references).
          const bool task = std::count(tasks_.begin(), tasks_.end(), &s) > 0;
          const std::string lambda_inv = task ? se + "_task.lambda_inv" : mobility(t->frame, c);
          std::string decompositions;
          if (task && std::count(shaped_.begin(), shaped_.end(), &s) > 0)
            decompositions = std::string(", ") + (s.acts("K_p") ? "&" + se + "_ctm.reference" : "nullptr") + ", " +
                             (s.acts("K_eps") ? "&" + se + "_cti.reference" : "nullptr");
          c << "  const control::CartesianDamping " << e << " = control::cartesian_damping(" << lambda_inv << ", "
            << se << "_Kp, " << se << "_Keps, " << e << "_design" << decompositions << ");\n";
          c << "  flags |= " << e << ".flags;\n";
          needs_mass_ = true;
          dampers_.push_back(t);
          break;
        }
        case ir::ControllerKind::kNullspaceDamper: {
          c << "  // NullspaceDamper " << el.name << ": beta_ns on the joint velocities that move no task damper, "
               "eqs. (3.36)-(3.40).\n";
          c << "  robot::Matrix " << e << "_B_q_su = robot::Matrix::Zero();\n";
          for (const ControllerTerms* d : dampers_)
            c << "  control::add_task_damping<" << n_ << ">(" << e << "_B_q_su, J_" << frame_id(d->frame) << ", "
              << id(d->element) << ".B);\n";
          c << scalars({{e + "_beta_ns", t->field("beta_ns")->front()}}, "  ");
          c << "  const control::JointDamping<" << n_ << "> " << e << " = control::complete_nullspace_damping<" << n_
            << ">(" << e << "_B_q_su, " << e << "_beta_ns);\n";
          c << "  flags |= " << e << ".flags;\n";
          nullspace_dampers_.push_back(t);
          break;
        }
        case ir::ControllerKind::kJointSpring: {
          c << "  // JointSpring " << el.name << ": U = 1/2 (q - q_rest)^T K (q - q_rest), torque -K (q - q_rest).\n";
          c << vector_n(*t->field("K"), e + "_K", "  ") << vector_n(*t->field("q_rest"), e + "_q_rest", "  ");
          c << "  const robot::Vector " << e << "_dq = q - " << e << "_q_rest;\n";
          c << "  // Its effort in the bond's orientation (the torque on the robot is -K dq).\n";
          c << "  const robot::Vector " << e << "_e = " << (t->sign > 0 ? "-" : "") << e << "_K.cwiseProduct(" << e
            << "_dq);\n";
          joint_springs_.push_back(t);
          break;
        }
        case ir::ControllerKind::kNullspaceProjection: {
          const ControllerTerms& s = spring_of(*t);
          const std::string rows = task_rows(s);
          c << "  // NullspaceProjection " << el.name << " of " << g_.elements[std::size_t(s.element)].name
            << "'s task (" << rows.substr(1) << " rows): N = I - J^T Jbar^T, eqs. (3.13), (3.15).\n";
          c << "  const control::NullspaceProjector<" << n_ << "> " << e << " = control::nullspace_projector<" << n_
            << ">(J_" << frame_id(t->frame) << ", M_inv, control::TaskRows::" << rows << ");\n";
          c << "  flags |= " << e << ".flags;\n";
          needs_mass_ = needs_projection_ = true;
          break;
        }
        case ir::ControllerKind::kDynamicDecoupling: {
          const ControllerTerms& s = spring_of(*t);
          const std::string rows = task_rows(s);
          c << "  // DynamicDecoupling " << el.name << " of " << g_.elements[std::size_t(s.element)].name << "'s task ("
            << rows.substr(1) << " rows): F^ = Lambda Lambda_d^-1 F, sec. 3.5.\n";
          c << scalars({{e + "_task_mass", t->field("task_mass") ? t->field("task_mass")->front() : ex(1)},
                        {e + "_task_inertia", t->field("task_inertia") ? t->field("task_inertia")->front() : ex(1)}},
                       "  ");
          const std::string lambda_inv = mobility(t->frame, c);
          c << "  const Eigen::Matrix<double, 6, 6> " << e << "_modulus = control::decoupling_modulus(" << lambda_inv
            << ", control::TaskRows::" << rows << ", " << e << "_task_mass, " << e << "_task_inertia, flags);\n";
          needs_mass_ = needs_decoupling_ = true;
          break;
        }
        case ir::ControllerKind::kGravityCompensation:
          c << "  // GravityCompensation " << el.name << ": g(q) = dU_g/dq, energy -U_g(q).\n";
          c << "  const robot::Vector " << e << "_e = " << sign << "robot::gravity_torques(q_config, gravity);\n";
          gravity_.push_back(t);
          break;
        case ir::ControllerKind::kNone: break;
      }
    }
    if (budget_) c << energy_budget(*budget_);
    return c.str();
  }

  // The energy budget's cycle (sec. 4.3.3), after every spring: their
  // energies decide kappa and rho; the bond program then applies them.
  std::string energy_budget(const ControllerTerms& b) {
    std::ostringstream c;
    const std::string e = id(b.element);
    std::string U_q = "0.0", U_x = "0.0";
    for (const ControllerTerms* s : joint_springs_)
      U_q += " + 0.5 * " + id(s->element) + "_dq.dot(" + id(s->element) + "_K.cwiseProduct(" + id(s->element) + "_dq))";
    for (const ControllerTerms* s : springs_) U_x += " + " + id(s->element) + ".energy()";
    c << "  // EnergyBudget " << g_.elements[std::size_t(b.element)].name
      << ": L_c = T + U (eq. 4.8), kappa (eq. 4.10), rho and U* (eqs. 4.12, 4.13); the effective time\n"
         "  // advances only within the budget (eq. 4.11).\n";
    c << "  const double " << e << "_T = 0.5 * qd.dot(M * qd);\n";
    c << "  const control::EnergyBudgetStep<" << n_ << "> " << e << " = " << e << "_.update(" << e << "_T, " << U_q
      << ", " << U_x << ", q, period);\n";
    c << "  flags |= " << e << ".flags;\n";
    c << "  const double " << e << "_sqrt_kappa = std::sqrt(" << e << ".kappa);\n";
    c << "  // The joint potential's torque rho K* (q* - q), minus the gradient of U* (eq. 4.14).\n";
    c << "  const robot::Vector " << e << "_e = " << (b.sign > 0 ? "" : "-") << "(" << e << ".rho * " << e
      << "_.params().K_star) * (" << e << ".q_star - q);\n";
    return c.str();
  }

  // Before the springs: the budget's parameters, its start, and the
  // effective time the trajectories read.
  std::string energy_budget_start(const ControllerTerms& b) {
    std::ostringstream c;
    const std::string e = id(b.element);
    std::vector<std::pair<std::string, ex>> values;
    for (const char* f : {"L_max", "Omega", "K_star", "rho_max"})
      if (const std::vector<ex>* v = b.field(f)) values.emplace_back(e + "_params_" + f, v->front());
    c << "  if (!started_) {\n";
    c << "    control::EnergyBudgetParams " << e << "_params;\n";
    c << scalars(values, "    ");
    for (const auto& [name, value] : values) c << "    " << e << "_params." << name.substr(e.size() + 8) << " = " << name << ";\n";
    c << "    " << e << "_ = control::EnergyBudget<" << n_ << ">(q, " << e << "_params, t);\n  }\n";
    c << "  const double t_eff = " << e << "_.effective_time();\n";
    return c.str();
  }

  // The factor on a moving equilibrium's dU/dt: with a budget the
  // trajectories read the effective time, which advances by the period or
  // stands still (eq. 4.11), so the reference supplies power only in the
  // cycles it advances.
  std::string reference_rate() const {
    if (!budget_) return "";
    const std::string e = id(budget_->element);
    return "(" + e + "_.effective_time() > " + e + ".t_eff ? 1.0 : 0.0) * ";
  }

  ex time() const {
    // The time symbol of the equations (parameters and states have others).
    for (const ControllerTerms& t : eq_.controllers)
      if (const std::vector<ex>* p = t.field("position"))
        for (const ex& x : *p) {
          for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it)
            if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name() == "t") return *it;
        }
    return GiNaC::realsymbol("t");
  }

  // The bond program, sliced to what the torque reads.
  std::string bond_program(const equations::RobotTerms& r) {
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < eq_.program.size(); ++k) index[sym_name(eq_.program[k].target)] = k;
    std::set<std::size_t> needed;
    std::function<void(const ex&)> need = [&](const ex& e) {
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        if (!GiNaC::is_a<GiNaC::symbol>(*it)) continue;
        auto k = index.find(sym_name(*it));
        if (k == index.end() || !needed.insert(k->second).second) continue;
        need(eq_.program[k->second].value);
      }
    };
    for (const ex& t : r.applied_torque) need(t);
    std::ostringstream c;
    for (std::size_t k : needed) {
      const equations::Assignment& a = eq_.program[k];
      CppExprWriter w([this](const GiNaC::symbol& s) { return spell(s); }, sym_name(a.target) + "_t");
      w.assign("const double " + sym_name(a.target), a.value);
      c << w.body("  ");
    }
    CppExprWriter w([this](const GiNaC::symbol& s) { return spell(s); }, "tau_t");
    for (std::size_t k = 0; k < r.applied_torque.size(); ++k) w.assign("tau[" + std::to_string(k) + "]", r.applied_torque[k]);
    c << w.body("  ");
    return c.str();
  }

  // `target = P;` with P the power into the controller's resistors:
  // xi^T B xi per Cartesian damper, q'^T B_ns q' per nullspace damper, e^T f
  // per plain resistor (the robot's own damper is the plant's).
  std::string dissipated_power(const std::string& target) {
    std::ostringstream c;
    std::string sum;
    for (const ControllerTerms* d : dampers_) {
      const std::string e = id(d->element);
      c << "  const Eigen::Matrix<double, 6, 1> " << e << "_twist = J_" << frame_id(d->frame) << " * qd;\n";
      sum += (sum.empty() ? "" : " + ") + e + "_twist.dot(" + e + ".B * " + e + "_twist)";
    }
    for (const ControllerTerms* d : nullspace_dampers_)
      sum += (sum.empty() ? "" : " + ") + std::string("qd.dot(") + id(d->element) + ".B_ns * qd)";
    ex plain = 0;
    for (const equations::ResistorPort& r : eq_.resistors) {
      if (g_.elements[std::size_t(r.element)].controller != ir::ControllerKind::kNone || r.element == robot_->damper)
        continue;
      for (std::size_t k = 0; k < r.e.size(); ++k) plain += r.e[k] * r.f[k];
    }
    if (!plain.is_zero()) {
      CppExprWriter w([this](const GiNaC::symbol& sy) { return spell(sy); }, "resistor_power_t");
      w.assign("const double resistor_power", plain.expand());
      c << w.body("  ");
      sum += (sum.empty() ? "" : " + ") + std::string("resistor_power");
    }
    c << target << " = " << (sum.empty() ? "0.0" : sum) << ";\n";
    return c.str();
  }

  std::string step_body(const equations::RobotTerms& r) {
    std::string kernel_code = kernels();
    std::string program = bond_program(r);
    std::ostringstream c;
    c << "  if (!std::isfinite(t) || !q.allFinite() || !qd.allFinite()) {\n"
         "    // No command can be computed: hold the last finite one.\n"
         "    tau = tau_hold_;\n"
         "    if (telemetry != nullptr) {\n"
         "      *telemetry = Telemetry{};\n"
         "      telemetry->flags = static_cast<double>(control::Flags(control::Flag::kNonFiniteInput).bits());\n"
         "    }\n"
         "    return;\n  }\n";
    c << "  namespace robot = " << robot_ns() << ";\n";
    c << "  control::Flags flags;\n";
    for (const std::string& f : frames_) c << frame_kinematics(f);
    if (!gravity_.empty())
      c << "  // The model's gravity (world frame, m/s^2).\n  const Eigen::Vector3d gravity("
        << double_literal(robot_->gravity[0]) << ", " << double_literal(robot_->gravity[1]) << ", "
        << double_literal(robot_->gravity[2]) << ");\n";
    std::string mass = needs_mass_ || budget_ ? "  const robot::Matrix M = robot::mass_matrix(q_config);\n" : "";
    if (needs_mass_)
      mass += "  // M(q)^-1 by Cholesky (M(q) is symmetric positive definite).\n"
              "  const robot::Matrix M_inv = control::spd_inverse<" + std::to_string(n_) + ">(M);\n";
    if (stateful()) c << "  // The time since the last step (0 at the first).\n  const double period = t > t_last_ ? t - t_last_ : 0.0;\n";
    if (!guards_.empty())
      c << "  // The energy the dampers dissipated over the last period (rectangle rule), which pays for\n"
           "  // stiffness increases this cycle (eq. 3.52).\n"
           "  const double dissipated = period * dissipated_power_;\n";
    if (budget_) c << energy_budget_start(*budget_);
    c << mass << kernel_code;
    c << "  // The bond graph in causal order: the controller's torque at the joint port.\n" << program;
    c << "  if (!tau.allFinite()) {\n"
         "    tau = tau_hold_;\n"
         "    flags |= control::Flag::kNonFiniteInput;\n"
         "  }\n"
      << command_limits() << "  tau_hold_ = tau;\n";
    if (!guards_.empty())
      c << "  // The power the dampers dissipate now, for the next cycle's guards.\n"
        << dissipated_power("  dissipated_power_");
    if (stateful()) c << "  t_last_ = t;\n  started_ = true;\n";
    c << "  if (telemetry == nullptr) return;\n";
    c << "  Telemetry& tm = *telemetry;\n";
    std::string storage = "0.0", rate = "0.0", gravity_torque;
    for (const ControllerTerms* s : springs_) {
      const std::string e = id(s->element), f = frame_id(s->frame);
      c << "  tm.U_" << e << " = " << e << ".energy();\n";
      c << "  tm.e_" << e << " = " << e << ".dp.norm();\n";
      c << "  tm.e_" << e << "_rotation = 2.0 * std::atan2(" << e << ".b_Q_e.xyz.norm(), " << e << ".b_Q_e.w);\n";
      storage += " + tm.U_" + e;
      // dU/dt = -F^imp . V_b (+ the reference's supply).
      rate += " - " + e + ".wrench.vector().dot(J_" + f + " * qd)";
      if (s->moving) rate += " + " + reference_rate() + e + "_reference_power";
    }
    for (const ControllerTerms* js : joint_springs_) {
      const std::string e = id(js->element);
      c << "  tm.U_" << e << " = 0.5 * " << e << "_dq.dot(" << e << "_K.cwiseProduct(" << e << "_dq));\n";
      storage += " + tm.U_" + e;
      // dU/dt = -tau_spring . q', the torque being sign * e.
      rate += std::string(js->sign > 0 ? " - " : " + ") + e + "_e.dot(qd)";
    }
    for (const ControllerTerms* gc : gravity_) {
      const std::string e = id(gc->element);
      c << "  tm.U_" << e << " = -robot::potential_energy(q_config, gravity);\n";
      gravity_torque += " - " + e + "_e";
    }
    for (const ControllerTerms* s : shaped_) {
      const std::string e = id(s->element);
      for (const char* scaling : {"ctm", "cti"}) {
        if (!s->acts(scaling == std::string("ctm") ? "K_p" : "K_eps")) continue;
        const std::string factor = scaling == std::string("ctm") ? "gamma" : "mu";
        for (int j = 0; j < 3; ++j)
          c << "  tm." << scaling << "_" << e << "_" << j + 1 << " = " << e << "_" << scaling << ".values[" << j
            << "];\n  tm." << factor << "_" << e << "_" << j + 1 << " = " << e << "_" << scaling << ".factors[" << j
            << "];\n";
      }
    }
    for (const auto& [guard, tank] : guards_) {
      const std::string gid = symbolic::identifier(g_.guards[std::size_t(guard)].name);
      c << "  tm." << gid << (tank ? "_level" : "_budget") << " = " << gid << ".budget;\n";
      c << "  tm." << gid << "_injected = " << gid << ".injected;\n";
      c << "  tm." << gid << "_dissipated = " << gid << ".dissipated;\n";
    }
    if (!guards_.empty()) c << "  tm.dissipated_power = dissipated_power_;\n";
    if (budget_) {
      const std::string e = id(budget_->element);
      c << "  tm.kinetic_energy = " << e << "_T;\n";
      c << "  tm.l_c = " << e << "_T + " << e << ".kappa * (" << e << ".L_c - " << e << "_T);\n";
      c << "  tm.kappa = " << e << ".kappa;\n  tm.rho = " << e << ".rho;\n  tm.u_star = " << e << ".U_star;\n";
      c << "  tm.t_eff = " << e << ".t_eff;\n";
    }
    std::string reference;
    for (const ControllerTerms* s : springs_)
      if (s->moving) reference += " + " + reference_rate() + id(s->element) + "_reference_power";
    if (!reference.empty()) c << "  tm.reference_power = 0.0" << reference << ";\n";
    c << "  tm.storage = " << storage << ";\n";
    c << "  tm.storage_rate = " << rate << ";\n";
    c << "  tm.supplied_power = -(tau" << gravity_torque << ").dot(qd);\n";
    c << "  tm.flags = static_cast<double>(flags.bits());\n";
    // The sines and cosines of q once for every model function the step calls.
    std::string code = c.str();
    const std::string flags_line = "  control::Flags flags;\n";
    if (code.find("(q_config") != std::string::npos)
      code.insert(code.find(flags_line) + flags_line.size(),
                  "  const robot::Configuration q_config = robot::configuration(q);\n");
    return code;
  }

  // The joint torque limits (robot fields torque_limit and
  // torque_rate_limit): clamped to where the model declares them, else the
  // URDF's effort limits only flagged.
  bool clamps() const { return robot_->torque_limit > 0.0 || rate_limited(); }
  bool rate_limited() const { return std::isfinite(robot_->torque_rate_limit); }
  std::string command_limits() const {
    std::ostringstream c;
    if (!clamps()) {
      c << "  // Beyond the URDF's effort limits (no torque_limit declared: flagged, not clamped).\n"
           "  for (int i = 0; i < kDof; ++i)\n"
           "    if (std::abs(tau[i]) > kTorqueLimits[std::size_t(i)]) flags |= control::Flag::kTorqueLimit;\n";
      return c.str();
    }
    c << "  // Clamped to the torque limits" << (rate_limited() ? " and, after the first step, to the rate limit" : "")
      << ".\n  for (int i = 0; i < kDof; ++i) {\n"
         "    double lo = -kTorqueLimits[std::size_t(i)], hi = kTorqueLimits[std::size_t(i)];\n";
    if (rate_limited())
      c << "    if (started_) {\n"
           "      lo = std::max(lo, tau_hold_[i] - kTorqueRateLimit * period);\n"
           "      hi = std::min(hi, tau_hold_[i] + kTorqueRateLimit * period);\n"
           "    }\n";
    c << "    if (tau[i] < lo || tau[i] > hi) {\n"
         "      flags |= control::Flag::kTorqueLimit;\n"
         "      tau[i] = std::clamp(tau[i], lo, hi);\n"
         "    }\n  }\n";
    return c.str();
  }

  // The robot's name, q0 and torque limits, for the code around step().
  std::string robot_constants() const {
    std::ostringstream h;
    const std::vector<double>& q0 = g_.elements[std::size_t(robot_->q_storage)].state->initial;
    auto list = [](const std::vector<double>& v) {
      std::string s;
      for (double x : v)
        s += (s.empty() ? "" : ", ") + (std::isinf(x) ? std::string("std::numeric_limits<double>::infinity()")
                                                      : double_literal(x));
      return s;
    };
    std::vector<double> limits;
    for (const robot::Joint& j : robot_->model->joints())
      limits.push_back(j.effort_limit > 0.0 ? (robot_->torque_limit > 0.0 ? robot_->torque_limit : 1.0) * j.effort_limit
                                            : std::numeric_limits<double>::infinity());
    h << "  /// The robot this controller was generated for, and its initial configuration q0 (rad or m).\n"
      << "  static constexpr std::string_view kRobotName = \"" << robot_->name << "\";\n"
      << "  static constexpr std::array<double, kDof> kQ0 = {" << list(q0) << "};\n"
      << "  /// The torque limit per joint (N*m or N): "
      << (robot_->torque_limit > 0.0 ? double_literal(robot_->torque_limit) + " times the URDF's effort limit"
                                     : std::string("the URDF's effort limit"))
      << (clamps() ? "; step() clamps to it" : "; step() flags a command beyond it (kTorqueLimit)")
      << ".\n  /// The joint position limits are " << robot_ns() << "::kLowerLimits and kUpperLimits.\n"
      << "  static constexpr std::array<double, kDof> kTorqueLimits = {" << list(limits) << "};\n";
    if (rate_limited())
      h << "  /// The largest change of the command per second (N*m/s or N/s), torque_rate_limit.\n"
        << "  static constexpr double kTorqueRateLimit = " << double_literal(robot_->torque_rate_limit) << ";\n";
    h << "\n";
    return h.str();
  }

  const std::string& robot_ns() const { return shared_.cpp_namespace; }

  // X_<frame> and J_<frame> (the body Jacobian) at q: the robot header's
  // functions for a link, those of its link and a constant offset for a
  // frame the model declares at an offset (J_b = Ad(link_H_frame)^-1 J_b,link).
  std::string frame_kinematics(const std::string& frame) const {
    std::ostringstream c;
    const std::string f = symbolic::identifier(frame);
    const robot::Frame& fr = *robot_->model->find_frame(frame);
    const std::string link = robot::cpp_identifier(fr.link);
    if (fr.is_link) {
      c << "  const spatial::SE3 X_" << f << " = robot::pose_" << link << "(q_config);\n";
      c << "  const robot::Jacobian J_" << f << " = robot::body_jacobian_" << link << "(q_config);\n";
      return c.str();
    }
    const spatial::SE3& o = fr.link_H_frame;
    c << "  // Frame " << frame << ": link " << fr.link << " at the offset " << fr.link << "_H_" << frame
      << ".\n  spatial::SE3 " << f << "_offset;\n  " << f << "_offset.R << ";
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) c << double_literal(o.R(r, k)) << (r == 2 && k == 2 ? ";\n" : ", ");
    c << "  " << f << "_offset.p << " << double_literal(o.p[0]) << ", " << double_literal(o.p[1]) << ", "
      << double_literal(o.p[2]) << ";\n";
    c << "  const spatial::SE3 X_" << f << " = robot::pose_" << link << "(q_config) * " << f << "_offset;\n";
    c << "  const robot::Jacobian J_" << f << " = spatial::adjoint_inverse(" << f << "_offset) * robot::body_jacobian_"
      << link << "(q_config);\n";
    return c.str();
  }

  bool offset_frames() const {
    return std::any_of(frames_.begin(), frames_.end(),
                       [this](const std::string& f) { return !robot_->model->find_frame(f)->is_link; });
  }

  // The kernels compiled once per joint count (kernel_files.h).
  bool uses_kernels() const {
    return needs_mass_ || needs_shaping_ || needs_projection_ || needs_decoupling_ || !nullspace_dampers_.empty();
  }

  // The Telemetry's fields: name and documentation, in order.
  std::vector<std::pair<std::string, std::string>> telemetry_fields() const {
    std::vector<std::pair<std::string, std::string>> fields;
    for (const ControllerTerms* s : springs_) {
      const std::string& name = g_.elements[std::size_t(s->element)].name;
      fields.emplace_back("U_" + id(s->element), "energy of CartesianSpring " + name + ", J");
      fields.emplace_back("e_" + id(s->element), "distance of " + name + "'s frame from its equilibrium, m");
      fields.emplace_back("e_" + id(s->element) + "_rotation",
                          "rotation angle of " + name + "'s frame from its equilibrium, rad");
    }
    for (const ControllerTerms* js : joint_springs_)
      fields.emplace_back("U_" + id(js->element), "energy of JointSpring " + g_.elements[std::size_t(js->element)].name + ", J");
    for (const ControllerTerms* gc : gravity_)
      fields.emplace_back("U_" + id(gc->element), "energy -U_g(q) of GravityCompensation " +
                                                      g_.elements[std::size_t(gc->element)].name + ", J");
    for (const ControllerTerms* s : shaped_) {
      const std::string e = id(s->element), name = g_.elements[std::size_t(s->element)].name;
      if (s->acts("K_p"))
        for (int j = 1; j <= 3; ++j) {
          fields.emplace_back("ctm_" + e + "_" + std::to_string(j),
                              "constrained task mass of " + name + " along principal direction " + std::to_string(j) +
                                  " (largest mobility first; inf: no consistent motion), kg");
          fields.emplace_back("gamma_" + e + "_" + std::to_string(j),
                              "its stiffness scaling gamma_" + std::to_string(j) + " (eq. 3.24), 1");
        }
      if (s->acts("K_eps"))
        for (int j = 1; j <= 3; ++j) {
          fields.emplace_back("cti_" + e + "_" + std::to_string(j),
                              "constrained task inertia of " + name + " about principal direction " + std::to_string(j) +
                                  " (largest mobility first; inf: no consistent motion), kg*m^2");
          fields.emplace_back("mu_" + e + "_" + std::to_string(j),
                              "its stiffness scaling mu_" + std::to_string(j) + " (eq. 3.31), 1");
        }
    }
    for (const auto& [guard, tank] : guards_) {
      const std::string gid = symbolic::identifier(g_.guards[std::size_t(guard)].name);
      fields.emplace_back(gid + (tank ? "_level" : "_budget"),
                          tank ? "energy in tank " + gid + " after the cycle, J"
                               : "dissipated energy check " + gid + " keeps for later increases, J");
      fields.emplace_back(gid + "_injected", "energy the admitted stiffness changes injected this cycle, J");
      fields.emplace_back(gid + "_dissipated", "dissipated energy credited this cycle, J");
    }
    if (!guards_.empty())
      fields.emplace_back("dissipated_power", "power the controller's dampers dissipate at the sample, W");
    if (budget_) {
      fields.emplace_back("kinetic_energy", "T = 1/2 q'^T M(q) q', J");
      fields.emplace_back("l_c", "controlled energy T + kappa (U(dq) + U(dp, eps)) the budget bounds (eqs. 4.8, 4.10), J");
      fields.emplace_back("kappa", "potential scaling kappa (eq. 4.10), 1");
      fields.emplace_back("rho", "joint-potential stiffening rho (eq. 4.13), 1");
      fields.emplace_back("u_star", "joint potential U* about the stored q* (eq. 4.12), J");
      fields.emplace_back("t_eff", "effective time the trajectories read (eq. 4.11), s");
    }
    if (std::any_of(springs_.begin(), springs_.end(), [](const ControllerTerms* s) { return s->moving; }))
      fields.emplace_back("reference_power", "dU/dt at fixed q: the power the moving equilibria (trajectories) "
                                             "supply to the springs, W");
    fields.emplace_back("storage", "S: the springs' energies (gravity compensation excluded), J");
    fields.emplace_back("storage_rate", "S' at the sample, W");
    fields.emplace_back("supplied_power", "-(tau - tau_g)^T q', the power the robot supplies to the controller "
                                          "(gravity compensation excluded), W");
    fields.emplace_back("flags", "bits of bondc::control::Flag raised by the kernels");
    return fields;
  }

  std::string telemetry() const {
    std::ostringstream h;
    const std::vector<std::pair<std::string, std::string>> fields = telemetry_fields();
    h << "  /// One step's telemetry (SI).\n  struct Telemetry {\n";
    for (const auto& [name, doc] : fields) h << "    double " << name << " = 0.0;  ///< " << doc << "\n";
    h << "\n    /// Calls f(name, value) for every field, in a fixed order.\n";
    h << "    template <class F>\n    void for_each(F&& f) const {\n";
    for (const auto& [name, doc] : fields) h << "      f(std::string_view(\"" << name << "\"), " << name << ");\n";
    h << "    }\n  };\n\n";
    return h.str();
  }

  // The banner of both files.
  std::string banner() const {
    return "// Generated by bondc from " + o_.source_label + " (model " + g_.model + "). Do not edit.\n" +
           "// Regenerate: " + o_.command_line + "\n";
  }

  // The class: its constants, Params, Telemetry, step()'s declaration and
  // the state. Only what these need is included, so that a file using the
  // controller compiles fast; step() is defined in source().
  std::string header() const {
    std::ostringstream h;
    h << banner() << "#pragma once\n\n";
    h << "#include <array>\n#include <limits>\n#include <string_view>\n\n#include <Eigen/Core>\n\n";
    // Telemetry::flags holds control::Flag bits.
    h << "#include \"bondc/control/flags.h\"\n";
    if (std::any_of(guards_.begin(), guards_.end(), [](const auto& g) { return !g.second; }))
      h << "#include \"bondc/control/hierarchical_passivity_check.h\"\n";
    if (budget_) h << "#include \"bondc/control/energy_budget.h\"\n";
    if (std::any_of(guards_.begin(), guards_.end(), [](const auto& g) { return g.second; }))
      h << "#include \"bondc/control/tank_guarded_stiffness.h\"\n";
    h << "\nnamespace " << o_.cpp_namespace << " {\n\n";
    h << "/// Controller " << g_.model << " for robot " << robot_->name << " (" << n_ << " joints): the torque its\n"
         "/// elements apply at the joint port, from the measured q and q'.\n";
    h << "class " << cls_ << " {\n public:\n";
    h << "  static constexpr int kDof = " << n_ << ";\n";
    h << "  using Vector = Eigen::Matrix<double, kDof, 1>;\n\n";
    h << robot_constants();
    h << params_struct(g_) << telemetry();
    h << "  " << cls_ << "() = default;\n";
    h << "  explicit " << cls_ << "(const Params& params) noexcept : p_(params) {}\n";
    h << "  const Params& params() const noexcept { return p_; }\n";
    h << "  Params& params() noexcept { return p_; }\n\n";
    h << "  /// The joint torque command at time t (s) for the measured joint positions q\n"
         "  /// and velocities qd; telemetry, when given, is filled. A non-finite input\n"
         "  /// holds the last finite command (zero before the first) and sets the\n"
         "  /// flag kNonFiniteInput. noexcept, no heap allocation. Defined in\n"
         "  /// " << o_.stem << ".cpp.\n";
    h << "  void step(double t, const Vector& q, const Vector& qd, Vector& tau, Telemetry* telemetry = nullptr) noexcept;\n\n";
    h << " private:\n  Params p_;\n  Vector tau_hold_ = Vector::Zero();\n";
    if (!guards_.empty())
      h << "  // The guards' state, updated once per step: the stiffnesses of the last cycle K^pre' (sec. 3.4.6),\n"
           "  // the dissipation that pays the next cycle's increases.\n"
        << members_ << "  double dissipated_power_ = 0.0;\n";
    if (budget_)
      h << "  // The energy budget's state: effective time and the stored configuration q* (eqs. 4.11, 4.12).\n"
        << "  control::EnergyBudget<" << n_ << "> " << id(budget_->element) << "_{Vector::Zero()};\n";
    if (stateful())
      h << "  double t_last_ = std::numeric_limits<double>::quiet_NaN();\n"
           "  bool started_ = false;\n";
    h << "};\n\n}  // namespace " << o_.cpp_namespace << "\n";
    return h.str();
  }

  // step(), with the kernels, the robot's code and the runtime it calls.
  std::string source(const std::string& step) const {
    std::ostringstream c;
    c << banner() << "\n#include \"" << o_.stem << ".h\"\n\n";
    c << "#include <algorithm>\n#include <cmath>\n\n";
    c << "#include \"bondc/control/cartesian_damping.h\"\n#include \"bondc/control/cartesian_impedance.h\"\n";
    if (needs_shaping_)
      c << "#include \"bondc/control/consistent_task_hierarchy.h\"\n"
           "#include \"bondc/control/constrained_task_inertia.h\"\n"
           "#include \"bondc/control/constrained_task_mass.h\"\n";
    if (!nullspace_dampers_.empty()) c << "#include \"bondc/control/joint_damping.h\"\n";
    if (needs_decoupling_) c << "#include \"bondc/control/dynamic_decoupling.h\"\n";
    if (needs_projection_) c << "#include \"bondc/control/nullspace_projection.h\"\n";
    if (needs_mass_) c << "#include \"bondc/control/spd_inverse.h\"\n";
    if (offset_frames()) c << "#include \"bondc/spatial/adjoint.h\"\n";
    c << "#include \"bondc/spatial/se3.h\"\n";
    c << "\n// The robot's kinematics and dynamics, shared by its controllers.\n#include \"" << shared_.header_name
      << "\"\n";
    if (uses_kernels())
      c << "// The kernels for " << n_ << " joints, compiled once.\n#include \"" << kernel_header_name(n_) << "\"\n";
    c << "\nnamespace " << o_.cpp_namespace << " {\n\n";
    c << "void " << cls_ << "::step(double t, const Vector& q, const Vector& qd, Vector& tau, Telemetry* telemetry) "
      << "noexcept {\n" << step << "}\n\n}  // namespace " << o_.cpp_namespace << "\n";
    return c.str();
  }

  const ir::Graph& g_;
  const Equations& eq_;
  const ControllerCodegenOptions& o_;
  std::string cls_;
  const ir::Robot* robot_ = nullptr;
  SharedRobot shared_;
  std::size_t n_ = 0;
  std::map<std::string, std::string> symbol_;
  std::vector<std::string> unbound_;
  std::vector<std::string> frames_;
  std::set<std::string> mobilities_;  // frames whose J_b M^-1 J_b^T step() has computed
  std::vector<const ControllerTerms*> springs_, joint_springs_, gravity_, dampers_, nullspace_dampers_, shaped_;
  std::vector<const ControllerTerms*> tasks_;  // the springs of shaping hierarchies
  std::map<int, std::vector<Subsystem>> guarded_;  // guard -> its subsystems, priority order
  std::vector<std::pair<int, bool>> guards_;       // guard, is a tank
  std::string members_;                            // the guards' member declarations
  bool needs_mass_ = false;
  bool needs_projection_ = false;
  bool needs_decoupling_ = false;
  bool needs_shaping_ = false;
  const ControllerTerms* budget_ = nullptr;
  bool stateful() const { return !guards_.empty() || budget_ || rate_limited(); }
};

}  // namespace

bool is_controller_model(const ir::Graph& graph) {
  return std::any_of(graph.elements.begin(), graph.elements.end(),
                     [](const ir::Element& e) { return e.controller != ir::ControllerKind::kNone; });
}

GeneratedController generate_controller(const ir::Graph& graph, const Equations& eq,
                                        const ControllerCodegenOptions& options) {
  return Generator(graph, eq, options).run();
}

ControllerCodegenOptions generate_command_options(const std::string& input, const std::string& top) {
  ControllerCodegenOptions o;
  o.stem = std::filesystem::path(input).stem().string();
  o.source_label = input;
  o.command_line = "bondc generate " + input + (top.empty() ? "" : " --top " + top) + " -o DIR";
  return o;
}

}  // namespace bondc::codegen
