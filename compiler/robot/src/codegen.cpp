#include "bondc/robot/codegen.h"

#include <cctype>
#include <cmath>
#include <cstddef>
#include <sstream>

#include "bondc/spatial/skew.h"
#include "tape.h"

namespace bondc::robot {

namespace {

using detail::constant;
using detail::M3;
using detail::SE3S;
using detail::Sym;
using detail::Tape;
using detail::Term;
using detail::V3;

// URDF rotations given as rpy with pi/2 rounded to 16 digits produce entries
// such as 6e-17 or 1 - 1e-16. Entries this close to -1, 0 or 1 are rounded so
// the generated code drops the corresponding products; the change to the
// kinematics (< 1e-12) is far below the 1e-10 cross-validation tolerance.
constexpr double kSnap = 1e-12;

double snap(double v) {
  for (const double target : {-1.0, 0.0, 1.0}) {
    if (std::fabs(v - target) < kSnap) {
      return target;
    }
  }
  return v;
}

M3 const_rotation(const Eigen::Matrix3d& m) {
  M3 out;
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      out[r][c] = constant(snap(m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c))));
    }
  }
  return out;
}

V3 const_vector(const Eigen::Vector3d& v) {
  return {constant(v.x()), constant(v.y()), constant(v.z())};
}

SE3S const_se3(const spatial::SE3& h) { return SE3S{const_rotation(h.R), const_vector(h.p)}; }

}  // namespace

std::string cpp_identifier(const std::string& name) {
  std::string out;
  for (const char ch : name) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') ||
                    (ch >= '0' && ch <= '9') || ch == '_';
    out += ok ? ch : '_';
  }
  if (out.empty() || (out[0] >= '0' && out[0] <= '9')) {
    out = "f_" + out;
  }
  return out;
}

namespace {

std::string identifier(const std::string& name) { return cpp_identifier(name); }

std::string idx(int i) { return std::to_string(i); }

// Spatial inertia of a body about its frame origin, in (m, h = m c, I_O) form:
// in (v, w) ordering the 6x6 matrix is [m 1, -skew(h); skew(h), I_O].
struct InertiaS {
  Sym m;
  V3 h;
  M3 I;  // symmetric
};

InertiaS const_inertia(const Inertia& in) {
  const Eigen::Vector3d h = in.mass * in.com;
  // Parallel-axis theorem to the frame origin: I_O = I_c + m (|c|^2 1 - c c^T).
  const Eigen::Matrix3d io =
      in.inertia_com +
      in.mass * (in.com.squaredNorm() * Eigen::Matrix3d::Identity() - in.com * in.com.transpose());
  InertiaS out;
  out.m = constant(in.mass);
  out.h = const_vector(h);
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      out.I[r][c] = constant(io(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)));
    }
  }
  return out;
}

// A 6-vector as (linear, angular) = (v, w) for motions, (f, m) for forces.
struct Six {
  V3 lin;
  V3 ang;
};

Six zero_six() { return Six{detail::cv3(0, 0, 0), detail::cv3(0, 0, 0)}; }

class Generator {
 public:
  Generator(const RobotModel& model, const CodegenOptions& options)
      : model_(model), options_(options), n_(model.dof()) {}

  CodegenResult run() {
    std::vector<const Frame*> frames;
    for (const std::string& name : options_.frames) {
      const Frame* f = model_.find_frame(name);
      if (f == nullptr) {
        return CodegenResult{{}, {}, model_.source() + ": error: unknown link or frame '" + name +
                                         "' in robot '" + model_.name() + "'"};
      }
      frames.push_back(f);
    }
    std::ostringstream out;
    banner(out, frames);
    out << "#pragma once\n\n#include <array>\n#include <cmath>\n#include <string_view>\n\n"
           "#include <Eigen/Core>\n\n#include \"bondc/spatial/se3.h\"\n\n";
    out << "namespace " << ns() << " {\n\n";
    constants(out);
    configuration(out);
    link_poses(out);
    for (const Frame* f : frames) {
      frame_functions(out, *f);
    }
    mass_matrix(out);
    potential_energy(out);
    rnea(out, "gravity_torques",
         "/// Gravity torques g(q) = dU_g/dq (N m or N): the joint torques that hold the\n"
         "/// robot still against gravity (eq. 3.1). RNEA with qd = qdd = 0.\n",
         gravity_parameter(), gravity_argument(), false, false, true);
    rnea(out, "coriolis_torques",
         "/// Centrifugal and Coriolis torques C(q, qd) qd (eq. 3.1), RNEA with qdd = 0\n"
         "/// and no gravity.\n",
         ", const Vector& qd", ", qd", true, false, false);
    rnea(out, "inverse_dynamics",
         "/// Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone,\n"
         "/// RBDA table 5.1, in body frames): tau = M(q) qdd + C(q, qd) qd + g(q).\n"
         "/// Joint damping is not included (see kDamping).\n",
         ", const Vector& qd, const Vector& qdd" + gravity_parameter(), ", qd, qdd" + gravity_argument(), true, true,
         true);
    kinetic_energy_gradient(out);
    out << "}  // namespace " << ns() << "\n";
    if (options_.out_of_line_header_name.empty()) {
      return CodegenResult{out.str(), {}, {}};
    }
    // Guarded, so that a build system may compile it through a file that
    // includes the sources of several models (bondc_generate()).
    std::string guard = "BONDC_SOURCE_";
    for (const char ch : ns()) {
      // One '_' for "::" (two would make a reserved identifier).
      if (ch != ':' || guard.back() != '_') {
        guard += ch == ':' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
      }
    }
    std::ostringstream src;
    banner(src, frames);
    src << "// The definitions of the functions " << options_.out_of_line_header_name
        << " declares.\n\n#ifndef " << guard << "\n#define " << guard << "\n\n#include \""
        << options_.out_of_line_header_name << "\"\n\n#include <cmath>\n\n"
        << "namespace " << ns() << " {\n\n"
        << source_.str() << "}  // namespace " << ns() << "\n\n#endif  // " << guard << "\n";
    return CodegenResult{out.str(), src.str(), {}};
  }

 private:
  [[nodiscard]] std::string ns() const {
    return options_.cpp_namespace.empty() ? "bondc::robots::" + identifier(model_.name())
                                          : options_.cpp_namespace;
  }

  // Emits a function: defined inline in the header, or declared there and
  // defined in the source (CodegenOptions::out_of_line_header_name).
  void function(std::ostringstream& out, const std::string& doc, const std::string& signature,
                const std::string& definition) {
    if (options_.out_of_line_header_name.empty()) {
      out << doc << "[[nodiscard]] inline " << signature << " {\n" << definition;
      return;
    }
    out << doc << "[[nodiscard]] " << signature << ";\n\n";
    source_ << signature << " {\n" << definition;
  }

  // Emits a function of the configuration, `RESULT NAME(const Configuration&
  // config PARAMS)` whose body reads config (declare_q()), and its overload
  // for q alone, which evaluates configuration(q) first. `params` are the
  // arguments after the configuration (", const Vector& qd"), `args` their
  // names (", qd").
  void function_of_q(std::ostringstream& out, const std::string& doc, const std::string& result,
                     const std::string& name, const std::string& params, const std::string& args,
                     const std::string& definition) {
    function(out, doc, result + " " + name + "(const Configuration& config" + params + ") noexcept", definition);
    out << "/// The same for q alone: evaluates configuration(q) first.\n[[nodiscard]] inline " << result << " "
        << name << "(const Vector& q" << params << ") noexcept {\n  return " << name << "(configuration(q)" << args
        << ");\n}\n\n";
  }

  // Gravity in the world frame: the argument's entries, or the constants.
  V3 gravity(Tape& t) const {
    if (!options_.gravity_argument) {
      return detail::cv3(options_.gravity.x(), options_.gravity.y(), options_.gravity.z());
    }
    return {t.input("gx", "gravity[0]"), t.input("gy", "gravity[1]"), t.input("gz", "gravity[2]")};
  }
  [[nodiscard]] std::string gravity_parameter() const {
    return options_.gravity_argument ? ", const Eigen::Vector3d& gravity" : "";
  }
  [[nodiscard]] std::string gravity_argument() const { return options_.gravity_argument ? ", gravity" : ""; }
  [[nodiscard]] std::vector<std::string> gravity_used(std::vector<std::string> params) const {
    if (options_.gravity_argument) {
      params.emplace_back("gravity");
    }
    return params;
  }

  [[nodiscard]] std::vector<const Frame*> link_frames() const {
    std::vector<const Frame*> out;
    for (const Frame& f : model_.frames()) {
      if (f.is_link) {
        out.push_back(&f);
      }
    }
    return out;
  }

  void banner(std::ostringstream& out, const std::vector<const Frame*>& frames) const {
    out << "// ==========================================================================\n"
           "// This file was generated by bondc-robotgen. Do not edit it by hand.\n";
    if (!options_.command_line.empty()) {
      out << "// Command: " << options_.command_line << "\n";
    }
    out << "// Robot: " << model_.name() << " (" << n_ << " joints) from "
        << (options_.source_label.empty() ? model_.source() : options_.source_label) << "\n";
    out << "// Frames:";
    for (const Frame* f : frames) {
      out << " " << f->name;
    }
    out << "\n"
           "//\n"
           "// Conventions: world = frame of the root link '"
        << model_.base_link()
        << "'; a_H_b = (a_R_b, a_p_b);\n"
           "// twists (v, w) and wrenches (f, m) as in Murray-Li-Sastry and eq. 3.2-3.4 of\n"
           "// Lachner (2022). "
        << (options_.gravity_argument
                ? std::string("Gravity (world frame) is an argument of the dynamics.\n")
                : "Gravity " + detail::format_double(options_.gravity.x()) + ", " +
                      detail::format_double(options_.gravity.y()) + ", " +
                      detail::format_double(options_.gravity.z()) + " m/s^2 in the world frame.\n")
        << ""
           "// The code is unrolled with the model's constants folded in; entries of\n"
           "// rotation constants within 1e-12 of -1, 0 or 1 are rounded to them.\n"
           "// Every function is noexcept and allocates nothing.\n"
           "// ==========================================================================\n";
  }

  void constants(std::ostringstream& out) const {
    const auto& joints = model_.joints();
    const auto list = [&](auto getter) {
      std::string s;
      for (std::size_t i = 0; i < joints.size(); ++i) {
        s += (i ? ", " : "") + getter(joints[i]);
      }
      return s;
    };
    const std::vector<const Frame*> links = link_frames();
    out << "/// Number of joints (and of generalised coordinates).\n"
           "inline constexpr int kDof = "
        << n_ << ";\n"
        << "/// Number of URDF links, the size of link_poses().\n"
           "inline constexpr int kNumLinks = "
        << links.size() << ";\n"
        << "/// Joint-space vector (q in rad or m, qd, qdd, tau).\n"
           "using Vector = Eigen::Matrix<double, kDof, 1>;\n"
           "/// Joint-space matrix (e.g. M(q), kg m^2).\n"
           "using Matrix = Eigen::Matrix<double, kDof, kDof>;\n"
           "/// Frame Jacobian, rows (v, w), one column per joint.\n"
           "using Jacobian = Eigen::Matrix<double, 6, kDof>;\n\n";
    out << "/// Joint names in coordinate order.\n"
           "inline constexpr std::array<std::string_view, kDof> kJointNames = {"
        << list([](const Joint& j) { return "\"" + j.name + "\""; }) << "};\n";
    std::string names;
    for (std::size_t k = 0; k < links.size(); ++k) {
      names += (k ? ", \"" : "\"") + links[k]->name + "\"";
    }
    out << "/// Link names in the order of link_poses().\n"
           "inline constexpr std::array<std::string_view, kNumLinks> kLinkNames = {"
        << names << "};\n";
    const auto num = [](double v) { return detail::format_double(v); };
    out << "/// Whether a joint has position limits (false for continuous joints).\n"
           "inline constexpr std::array<bool, kDof> kHasPositionLimits = {"
        << list([](const Joint& j) { return std::string(j.has_position_limits ? "true" : "false"); })
        << "};\n"
        << "/// Lower position limits, rad or m.\n"
           "inline constexpr std::array<double, kDof> kLowerLimits = {"
        << list([&](const Joint& j) { return num(j.lower); }) << "};\n"
        << "/// Upper position limits, rad or m.\n"
           "inline constexpr std::array<double, kDof> kUpperLimits = {"
        << list([&](const Joint& j) { return num(j.upper); }) << "};\n"
        << "/// Velocity limits, rad/s or m/s (0: none given).\n"
           "inline constexpr std::array<double, kDof> kVelocityLimits = {"
        << list([&](const Joint& j) { return num(j.velocity_limit); }) << "};\n"
        << "/// Effort limits, N m or N (0: none given).\n"
           "inline constexpr std::array<double, kDof> kEffortLimits = {"
        << list([&](const Joint& j) { return num(j.effort_limit); }) << "};\n"
        << "/// Viscous joint damping from the URDF, N m s/rad or N s/m.\n"
           "inline constexpr std::array<double, kDof> kDamping = {"
        << list([&](const Joint& j) { return num(j.damping); }) << "};\n";
    if (!options_.gravity_argument) {
      out << "/// Gravitational acceleration in the world frame, m/s^2.\n"
             "inline constexpr std::array<double, 3> kGravity = {"
          << num(options_.gravity.x()) << ", " << num(options_.gravity.y()) << ", "
          << num(options_.gravity.z()) << "};\n";
    }
    out << "\n";
  }

  // The Configuration type and configuration(q): the trigonometric functions
  // of the joint angles, evaluated once for all functions of one q.
  void configuration(std::ostringstream& out) const {
    out << "/// A configuration q with the cosines and sines of its revolute joints' angles\n"
           "/// (1 and 0 for prismatic joints). Every function of q below takes one: a\n"
           "/// controller that needs poses, Jacobians, M(q) and g(q) at the same q\n"
           "/// evaluates the trigonometric functions once (configuration(q)) instead of\n"
           "/// once per function.\n"
           "struct Configuration {\n"
           "  Vector q;\n"
           "  std::array<double, kDof> c;\n"
           "  std::array<double, kDof> s;\n"
           "};\n\n"
           "/// The Configuration of q.\n"
           "[[nodiscard]] inline Configuration configuration(const Vector& q) noexcept {\n"
           "  Configuration config;\n"
           "  config.q = q;\n";
    for (int i = 0; i < n_; ++i) {
      const bool revolute = model_.joints()[static_cast<std::size_t>(i)].type == JointType::kRevolute;
      out << "  config.c[" << i << "] = " << (revolute ? "std::cos(q[" + idx(i) + "])" : std::string("1.0")) << ";\n"
          << "  config.s[" << i << "] = " << (revolute ? "std::sin(q[" + idx(i) + "])" : std::string("0.0")) << ";\n";
    }
    out << "  return config;\n}\n\n";
  }

  // Declares the joint-position inputs from the Configuration: cos/sin of
  // revolute joints, q of prismatic ones.
  void declare_q(Tape& t) {
    c_.assign(static_cast<std::size_t>(n_), constant(0.0));
    s_.assign(static_cast<std::size_t>(n_), constant(0.0));
    q_.assign(static_cast<std::size_t>(n_), constant(0.0));
    for (int i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (model_.joints()[u].type == JointType::kRevolute) {
        c_[u] = t.input("c" + idx(i), "config.c[" + idx(i) + "]");
        s_[u] = t.input("s" + idx(i), "config.s[" + idx(i) + "]");
      } else {
        q_[u] = t.input("q" + idx(i), "config.q[" + idx(i) + "]");
      }
    }
  }

  [[nodiscard]] V3 axis(int i) const {
    const Eigen::Vector3d& a = model_.joints()[static_cast<std::size_t>(i)].axis;
    return {constant(snap(a.x())), constant(snap(a.y())), constant(snap(a.z()))};
  }

  // parent_H_i(q) = placement * J(q_i).
  SE3S parent_H_child(Tape& t, int i) {
    const Joint& j = model_.joints()[static_cast<std::size_t>(i)];
    const auto u = static_cast<std::size_t>(i);
    t.comment("joint " + idx(i) + " '" + j.name + "': parent_H_" + idx(i) + " = placement * J(q" +
              idx(i) + ")");
    const SE3S placement = const_se3(j.placement);
    const V3 a = axis(i);
    if (j.type == JointType::kRevolute) {
      // Rodrigues: Rot(a, q) = (1 + K^2) + sin(q) K - cos(q) K^2, K = skew(a).
      const Eigen::Vector3d av(a[0].value, a[1].value, a[2].value);
      const Eigen::Matrix3d K = spatial::skew(av);
      const Eigen::Matrix3d K2 = K * K;
      M3 rot;
      for (Eigen::Index r = 0; r < 3; ++r) {
        for (Eigen::Index c = 0; c < 3; ++c) {
          const double i_k2 = (r == c ? 1.0 : 0.0) + K2(r, c);
          rot[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] =
              t.lin(i_k2, {{K(r, c), s_[u]}, {-K2(r, c), c_[u]}});
        }
      }
      return SE3S{detail::m_mul_m(t, placement.R, rot), placement.p};
    }
    const V3 d = detail::m_mul_v(t, placement.R, detail::v_scale(t, q_[u], a));
    return SE3S{placement.R, detail::v_add(t, placement.p, d)};
  }

  // world_H_i for every body.
  std::vector<SE3S> world_poses(Tape& t, const std::vector<bool>& needed) {
    std::vector<SE3S> world(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
      if (!needed[static_cast<std::size_t>(i)]) {
        continue;
      }
      const SE3S local = parent_H_child(t, i);
      const int p = model_.joints()[static_cast<std::size_t>(i)].parent;
      world[static_cast<std::size_t>(i)] =
          p < 0 ? local : detail::se3_mul(t, world[static_cast<std::size_t>(p)], local);
    }
    return world;
  }

  // Bodies on the path from the base to `body` (inclusive).
  [[nodiscard]] std::vector<bool> support(int body) const {
    std::vector<bool> s(static_cast<std::size_t>(n_), false);
    for (int b = body; b >= 0; b = model_.joints()[static_cast<std::size_t>(b)].parent) {
      s[static_cast<std::size_t>(b)] = true;
    }
    return s;
  }

  SE3S frame_pose(Tape& t, const std::vector<SE3S>& world, const Frame& f) {
    const SE3S placement = const_se3(f.placement);
    if (f.body < 0) {
      return placement;
    }
    return detail::se3_mul(t, world[static_cast<std::size_t>(f.body)], placement);
  }

  // `  VAR(r, c) = VALUE;` per entry: plain stores (Eigen's comma
  // initialiser was a call per entry in perf, 2.5 % of a controller's step();
  // vectors are filled the same way).
  static std::string assign(const std::string& var, int r, int c, const std::string& value) {
    return "  " + var + "(" + idx(r) + ", " + idx(c) + ") = " + value + ";\n";
  }

  static std::string assign_se3(Tape& t, const std::string& var, const SE3S& h) {
    std::string s;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c) {
        s += assign(var + ".R", static_cast<int>(r), static_cast<int>(c), t.ref(h.R[r][c]));
      }
    }
    for (std::size_t r = 0; r < 3; ++r) {
      s += "  " + var + ".p[" + std::to_string(r) + "] = " + t.ref(h.p[r]) + ";\n";
    }
    return s;
  }

  void link_poses(std::ostringstream& out) {
    Tape t;
    declare_q(t);
    const std::vector<SE3S> world =
        world_poses(t, std::vector<bool>(static_cast<std::size_t>(n_), true));
    const std::vector<const Frame*> links = link_frames();
    std::vector<SE3S> poses;
    for (const Frame* f : links) {
      t.comment("link '" + f->name + "'");
      poses.push_back(frame_pose(t, world, *f));
    }
    std::string tail = "  std::array<spatial::SE3, kNumLinks> world_H_link;\n";
    for (std::size_t k = 0; k < poses.size(); ++k) {
      tail += assign_se3(t, "world_H_link[" + std::to_string(k) + "]", poses[k]);
    }
    tail += "  return world_H_link;\n}\n\n";
    function_of_q(out,
                  "/// Forward kinematics: world_H_link for every URDF link, in the order of\n"
                  "/// kLinkNames (link frames as in the URDF; links merged by fixed joints\n"
                  "/// included).\n",
                  "std::array<spatial::SE3, kNumLinks>", "link_poses", "", "", body(t, tail, {"config"}));
  }

  void frame_functions(std::ostringstream& out, const Frame& f) {
    const std::string id = identifier(f.name);
    const std::vector<bool> sup =
        f.body < 0 ? std::vector<bool>(static_cast<std::size_t>(n_), false) : support(f.body);
    {
      Tape t;
      declare_q(t);
      const SE3S pose = frame_pose(t, world_poses(t, sup), f);
      const std::string tail = "  spatial::SE3 world_H_frame;\n" +
                               assign_se3(t, "world_H_frame", pose) +
                               "  return world_H_frame;\n}\n\n";
      function_of_q(out, "/// Pose world_H_" + f.name + " of frame '" + f.name + "'.\n", "spatial::SE3",
                    "pose_" + id, "", "", body(t, tail, {"config"}));
    }
    for (const bool as_body : {false, true}) {
      Tape t;
      declare_q(t);
      const std::vector<SE3S> world = world_poses(t, sup);
      const SE3S pose = frame_pose(t, world, f);
      t.comment(as_body ? "columns: Ad(frame_H_world) of the hybrid columns (eq. 3.3)"
                     : "columns: (a x (p_frame - p_joint), a) or (a, 0), world axes");
      std::vector<Six> cols(static_cast<std::size_t>(n_), zero_six());
      for (int j = 0; j < n_; ++j) {
        const auto u = static_cast<std::size_t>(j);
        if (!sup[u]) {
          continue;
        }
        const V3 a_w = detail::m_mul_v(t, world[u].R, axis(j));
        Six col;
        if (model_.joints()[u].type == JointType::kRevolute) {
          col.ang = a_w;
          col.lin = detail::v_cross(t, a_w, detail::v_sub(t, pose.p, world[u].p));
        } else {
          col.ang = detail::cv3(0, 0, 0);
          col.lin = a_w;
        }
        if (as_body) {
          // The body twist has both parts in frame axes: R^T times the hybrid
          // parts (the hybrid linear part is already the origin's velocity).
          col.ang = detail::m_tmul_v(t, pose.R, col.ang);
          col.lin = detail::m_tmul_v(t, pose.R, col.lin);
        }
        cols[u] = col;
      }
      const std::string doc =
          as_body ? "/// Body Jacobian J_b(q) of frame '" + f.name +
                        "' (eq. 3.2): J_b(q) qd is the body\n"
                        "/// twist (v, w) of the frame relative to the world, expressed in the frame.\n"
                  : "/// Hybrid Jacobian of frame '" + f.name +
                        "': rows (v, w) are the velocity of the frame\n"
                        "/// origin and the angular velocity of the frame, both in world axes.\n";
      std::string tail = "  Jacobian J;\n";
      for (int j = 0; j < n_; ++j) {
        const Six& col = cols[static_cast<std::size_t>(j)];
        for (std::size_t r = 0; r < 3; ++r) {
          tail += assign("J", static_cast<int>(r), j, t.ref(col.lin[r]));
        }
        for (std::size_t r = 0; r < 3; ++r) {
          tail += assign("J", static_cast<int>(r) + 3, j, t.ref(col.ang[r]));
        }
      }
      tail += "  return J;\n}\n\n";
      function_of_q(out, doc, "Jacobian", std::string(as_body ? "body" : "hybrid") + "_jacobian_" + id, "", "",
                    body(t, tail, {"config"}));
    }
  }

  // Re-expresses a body inertia given in frame i in frame lambda, with
  // lambda_H_i = (R, p): h' = R h, I' = R I R^T, then shifted to lambda's origin:
  // h_l = h' + m p, I_l = I' + m (|p|^2 1 - p p^T) + 2 (p.h') 1 - h' p^T - p h'^T.
  static InertiaS transform_inertia(Tape& t, const SE3S& x, const InertiaS& in) {
    InertiaS out;
    out.m = in.m;
    const V3 h1 = detail::m_mul_v(t, x.R, in.h);
    out.h = detail::v_add(t, h1, detail::v_scale(t, in.m, x.p));
    const M3 RI = detail::m_mul_m(t, x.R, in.I);
    const Sym pp = detail::v_dot(t, x.p, x.p);
    const Sym ph = detail::v_dot(t, x.p, h1);
    const Sym diag = t.lin(0.0, {{1.0, in.m, pp}, {2.0, ph}});
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = r; c < 3; ++c) {
        const Sym rir = t.lin(0.0, {{1.0, RI[r][0], x.R[c][0]},
                                    {1.0, RI[r][1], x.R[c][1]},
                                    {1.0, RI[r][2], x.R[c][2]}});
        const Sym mp = mul(t, in.m, x.p[r]);
        out.I[r][c] = t.lin(0.0, {{1.0, rir},
                                  {r == c ? 1.0 : 0.0, diag},
                                  {-1.0, mp, x.p[c]},
                                  {-1.0, h1[r], x.p[c]},
                                  {-1.0, x.p[r], h1[c]}});
        out.I[c][r] = out.I[r][c];
      }
    }
    return out;
  }

  static Sym mul(Tape& t, Sym a, Sym b) { return detail::mul(t, a, b); }

  // The function body: live code, then `tail`. A parameter whose entries the
  // folded code never reads (e.g. q in g(q) of a robot moving in a horizontal
  // plane) is marked as deliberately unused.
  static std::string body(const Tape& t, const std::string& tail,
                          const std::vector<std::string>& params) {
    const std::string code = t.code(2);
    std::string guards;
    for (const std::string& p : params) {
      if (code.find(p + "[") == std::string::npos && code.find(p + ".") == std::string::npos) {
        guards += "  static_cast<void>(" + p + ");  // the result does not depend on " + p + "\n";
      }
    }
    return guards + code + tail;
  }

  static InertiaS add_inertia(Tape& t, const InertiaS& a, const InertiaS& b) {
    InertiaS out;
    out.m = detail::add(t, a.m, b.m);
    out.h = detail::v_add(t, a.h, b.h);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = r; c < 3; ++c) {
        out.I[r][c] = detail::add(t, a.I[r][c], b.I[r][c]);
        out.I[c][r] = out.I[r][c];
      }
    }
    return out;
  }

  // Force transform to the parent: lambda_F = (R f, R m + p x (R f)), the
  // dual of the twist adjoint (eq. 3.4 transposed).
  static Six force_to_parent(Tape& t, const SE3S& x, const Six& f) {
    // Operands are recorded one statement at a time: the order in which a
    // call's arguments are evaluated is unspecified, and the tape (hence the
    // generated text) must not depend on the compiler that built bondc.
    const V3 rf = detail::m_mul_v(t, x.R, f.lin);
    const V3 rm = detail::m_mul_v(t, x.R, f.ang);
    const V3 p_x_rf = detail::v_cross(t, x.p, rf);
    return Six{rf, detail::v_add(t, rm, p_x_rf)};
  }

  // Motion transform to the child: i_v = Ad(lambda_H_i)^-1 lambda_v.
  static Six motion_to_child(Tape& t, const SE3S& x, const Six& v) {
    return Six{detail::m_tmul_v(t, x.R, detail::v_sub(t, v.lin, detail::v_cross(t, x.p, v.ang))),
               detail::m_tmul_v(t, x.R, v.ang)};
  }

  // The joint's motion subspace S_i scaled by `s`: (0, a s) or (a s, 0).
  Six joint_motion(Tape& t, int i, Sym s) const {
    const V3 as = detail::v_scale(t, s, axis(i));
    if (model_.joints()[static_cast<std::size_t>(i)].type == JointType::kRevolute) {
      return Six{detail::cv3(0, 0, 0), as};
    }
    return Six{as, detail::cv3(0, 0, 0)};
  }

  // S_i^T f.
  Sym joint_project(Tape& t, int i, const Six& f) const {
    return detail::v_dot(
        t, axis(i),
        model_.joints()[static_cast<std::size_t>(i)].type == JointType::kRevolute ? f.ang : f.lin);
  }

  static Six six_add(Tape& t, const Six& a, const Six& b) {
    return Six{detail::v_add(t, a.lin, b.lin), detail::v_add(t, a.ang, b.ang)};
  }

  // I v for a spatial inertia in (m, h, I_O) form:
  // (m v - h x w, h x v + I_O w).
  static Six inertia_times(Tape& t, const InertiaS& in, const Six& v) {
    const V3 mv = detail::v_scale(t, in.m, v.lin);
    const V3 h_x_w = detail::v_cross(t, in.h, v.ang);
    const V3 lin = detail::v_sub(t, mv, h_x_w);
    const V3 h_x_v = detail::v_cross(t, in.h, v.lin);
    const V3 Iw = detail::m_mul_v(t, in.I, v.ang);
    return Six{lin, detail::v_add(t, h_x_v, Iw)};
  }

  void mass_matrix(std::ostringstream& out) {
    Tape t;
    declare_q(t);
    std::vector<SE3S> x(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
      x[static_cast<std::size_t>(i)] = parent_H_child(t, i);
    }
    std::vector<InertiaS> ic;
    for (const Joint& j : model_.joints()) {
      ic.push_back(const_inertia(j.inertia));
    }
    std::vector<std::vector<Sym>> m(static_cast<std::size_t>(n_),
                                    std::vector<Sym>(static_cast<std::size_t>(n_), constant(0.0)));
    // CRBA (Featherstone, RBDA table 6.2): composite inertias from the leaves
    // inwards, then M_ij = S_j^T (X* ... X* Ic_i S_i) along the path to the base.
    for (int i = n_ - 1; i >= 0; --i) {
      const auto u = static_cast<std::size_t>(i);
      const int parent = model_.joints()[u].parent;
      t.comment("body " + idx(i) + ": composite inertia, column " + idx(i));
      Six f = inertia_times(t, ic[u], joint_motion(t, i, constant(1.0)));
      m[u][u] = joint_project(t, i, f);
      for (int j = i; model_.joints()[static_cast<std::size_t>(j)].parent >= 0;) {
        f = force_to_parent(t, x[static_cast<std::size_t>(j)], f);
        j = model_.joints()[static_cast<std::size_t>(j)].parent;
        m[u][static_cast<std::size_t>(j)] = joint_project(t, j, f);
        m[static_cast<std::size_t>(j)][u] = m[u][static_cast<std::size_t>(j)];
      }
      if (parent >= 0) {
        const auto pu = static_cast<std::size_t>(parent);
        ic[pu] = add_inertia(t, ic[pu], transform_inertia(t, x[u], ic[u]));
      }
    }
    std::string tail = "  Matrix M;\n";
    for (int r = 0; r < n_; ++r) {
      for (int c = 0; c < n_; ++c) {
        tail += assign("M", r, c, t.ref(m[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]));
      }
    }
    tail += "  return M;\n}\n\n";
    function_of_q(out,
                  "/// Joint-space mass matrix M(q) (eq. 3.1), by the composite rigid body\n"
                  "/// algorithm. Symmetric positive definite; kg m^2, kg m or kg by joint types.\n",
                  "Matrix", "mass_matrix", "", "", body(t, tail, {"config"}));
  }

  void potential_energy(std::ostringstream& out) {
    Tape t;
    declare_q(t);
    const std::vector<SE3S> world =
        world_poses(t, std::vector<bool>(static_cast<std::size_t>(n_), true));
    const V3 g = gravity(t);
    t.comment("U_g = -g . sum_i (R_i h_i + m_i p_i), h_i = m_i c_i (first moment)");
    std::vector<Term> terms;
    for (int i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const InertiaS in = const_inertia(model_.joints()[u].inertia);
      const V3 rh = detail::m_mul_v(t, world[u].R, in.h);
      for (std::size_t k = 0; k < 3; ++k) {
        terms.push_back(Term{-1.0, g[k], rh[k]});
        terms.push_back(Term{-in.m.value, g[k], world[u].p[k]});
      }
    }
    const Sym u_g = t.lin(0.0, terms);
    const std::string tail = "  return " + t.ref(u_g) + ";\n}\n\n";
    function_of_q(out,
                  "/// Gravitational potential energy U_g(q) = -sum_i m_i g . c_i(q) (J), c_i the\n"
                  "/// world position of body i's centre of mass: zero with every centre of mass\n"
                  "/// at the world origin's height; gravity_torques(q) = dU_g/dq (eq. 3.1).\n",
                  "double", "potential_energy", gravity_parameter(), gravity_argument(),
                  body(t, tail, gravity_used({"config"})));
  }

  // dT/dq at fixed qd. Moving q_i turns the subtree of joint i by the screw
  // S_i relative to its parent; with V_p the parent's velocity and H_i the
  // subtree's spatial momentum, both in frame i, this gives
  //   dT/dq_i = H_i . (V_p x S_i) = H_i . (v_i x S_i)   (as S_i x S_i = 0),
  // so one velocity pass and one momentum pass suffice (O(n)).
  void kinetic_energy_gradient(std::ostringstream& out) {
    Tape t;
    declare_q(t);
    std::vector<Sym> qd(static_cast<std::size_t>(n_), constant(0.0));
    for (int i = 0; i < n_; ++i) {
      qd[static_cast<std::size_t>(i)] = t.input("qd" + idx(i), "qd[" + idx(i) + "]");
    }
    std::vector<SE3S> x(static_cast<std::size_t>(n_));
    std::vector<Six> v(static_cast<std::size_t>(n_)), h(static_cast<std::size_t>(n_));
    for (int i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      x[u] = parent_H_child(t, i);
      const int p = model_.joints()[u].parent;
      t.comment("body " + idx(i) + ": velocity and momentum");
      const Six vp = p < 0 ? zero_six() : v[static_cast<std::size_t>(p)];
      const Six vp_i = motion_to_child(t, x[u], vp);
      const Six sqd = joint_motion(t, i, qd[u]);
      v[u] = six_add(t, vp_i, sqd);
      h[u] = inertia_times(t, const_inertia(model_.joints()[u].inertia), v[u]);
    }
    std::vector<Sym> grad(static_cast<std::size_t>(n_), constant(0.0));
    for (int i = n_ - 1; i >= 0; --i) {
      const auto u = static_cast<std::size_t>(i);
      t.comment("body " + idx(i) + ": subtree momentum, dT/dq" + idx(i));
      const Six s_i = joint_motion(t, i, constant(1.0));
      // crm(v)(m) = (w x m_v + v x m_w, w x m_w).
      const V3 w_x_sv = detail::v_cross(t, v[u].ang, s_i.lin);
      const V3 v_x_sw = detail::v_cross(t, v[u].lin, s_i.ang);
      const Six vxs{detail::v_add(t, w_x_sv, v_x_sw), detail::v_cross(t, v[u].ang, s_i.ang)};
      grad[u] = t.lin(0.0, {{1.0, detail::v_dot(t, h[u].lin, vxs.lin)},
                            {1.0, detail::v_dot(t, h[u].ang, vxs.ang)}});
      const int p = model_.joints()[u].parent;
      if (p >= 0) {
        const auto pu = static_cast<std::size_t>(p);
        h[pu] = six_add(t, h[pu], force_to_parent(t, x[u], h[u]));
      }
    }
    std::string tail = "  Vector dT_dq;\n";
    for (int i = 0; i < n_; ++i) {
      tail += "  dT_dq[" + idx(i) + "] = " + t.ref(grad[static_cast<std::size_t>(i)]) + ";\n";
    }
    tail += "  return dT_dq;\n}\n\n";
    function_of_q(out,
                  "/// Gradient dT/dq of the kinetic energy T = 1/2 qd^T M(q) qd at fixed qd\n"
                  "/// (N m or N), i.e. C(q, qd)^T qd. In the port-Hamiltonian state (q, p),\n"
                  "/// p = M(q) qd and H = 1/2 p^T M^-1 p + U_g: dH/dq = g(q) - dT/dq, so\n"
                  "/// p' = tau - g(q) + kinetic_energy_gradient(q, qd) (eq. 3.1).\n",
                  "Vector", "kinetic_energy_gradient", ", const Vector& qd", ", qd", body(t, tail, {"config", "qd"}));
  }

  // `params` and `args`: the arguments after the configuration (function_of_q()).
  void rnea(std::ostringstream& out, const std::string& name, const std::string& doc, const std::string& params,
            const std::string& args, bool use_qd, bool use_qdd, bool use_gravity) {
    Tape t;
    declare_q(t);
    std::vector<Sym> qd(static_cast<std::size_t>(n_), constant(0.0));
    std::vector<Sym> qdd(static_cast<std::size_t>(n_), constant(0.0));
    for (int i = 0; i < n_; ++i) {
      if (use_qd) {
        qd[static_cast<std::size_t>(i)] = t.input("qd" + idx(i), "qd[" + idx(i) + "]");
      }
      if (use_qdd) {
        qdd[static_cast<std::size_t>(i)] = t.input("qdd" + idx(i), "qdd[" + idx(i) + "]");
      }
    }
    std::vector<SE3S> x(static_cast<std::size_t>(n_));
    std::vector<Six> v(static_cast<std::size_t>(n_)), a(static_cast<std::size_t>(n_)),
        f(static_cast<std::size_t>(n_));
    // The base accelerates upwards at -g instead of applying gravity to every
    // body (Featherstone's trick); spatial accelerations in body frames.
    Six base_a = zero_six();
    if (use_gravity) {
      const V3 g = gravity(t);
      base_a.lin = detail::v_scale(t, constant(-1.0), g);
    }
    for (int i = 0; i < n_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      x[u] = parent_H_child(t, i);
      const int p = model_.joints()[u].parent;
      t.comment("body " + idx(i) + ": velocity, acceleration, net force");
      const Six vp = p < 0 ? zero_six() : v[static_cast<std::size_t>(p)];
      const Six ap = p < 0 ? base_a : a[static_cast<std::size_t>(p)];
      const Six sqd = joint_motion(t, i, qd[u]);
      const Six vp_i = motion_to_child(t, x[u], vp);
      v[u] = six_add(t, vp_i, sqd);
      // a_i = X a_p + S qdd + v_i x S qd, with crm(v)(m) = (w x m_v + v x m_w, w x m_w).
      const V3 w_x_sv = detail::v_cross(t, v[u].ang, sqd.lin);
      const V3 v_x_sw = detail::v_cross(t, v[u].lin, sqd.ang);
      const Six cross{detail::v_add(t, w_x_sv, v_x_sw), detail::v_cross(t, v[u].ang, sqd.ang)};
      const Six ap_i = motion_to_child(t, x[u], ap);
      const Six sqdd = joint_motion(t, i, qdd[u]);
      const Six a_joint = six_add(t, ap_i, sqdd);
      a[u] = six_add(t, a_joint, cross);
      const InertiaS in = const_inertia(model_.joints()[u].inertia);
      // f_i = I a_i + v_i x* I v_i, crf(v)(f) = (w x f_f, v x f_f + w x f_m).
      const Six iv = inertia_times(t, in, v[u]);
      const V3 w_x_fv = detail::v_cross(t, v[u].ang, iv.lin);
      const V3 v_x_fv = detail::v_cross(t, v[u].lin, iv.lin);
      const V3 w_x_fw = detail::v_cross(t, v[u].ang, iv.ang);
      const Six bias{w_x_fv, detail::v_add(t, v_x_fv, w_x_fw)};
      const Six ia = inertia_times(t, in, a[u]);
      f[u] = six_add(t, ia, bias);
    }
    std::vector<Sym> tau(static_cast<std::size_t>(n_), constant(0.0));
    for (int i = n_ - 1; i >= 0; --i) {
      const auto u = static_cast<std::size_t>(i);
      t.comment("body " + idx(i) + ": joint torque, force to the parent");
      tau[u] = joint_project(t, i, f[u]);
      const int p = model_.joints()[u].parent;
      if (p >= 0) {
        const auto pu = static_cast<std::size_t>(p);
        f[pu] = six_add(t, f[pu], force_to_parent(t, x[u], f[u]));
      }
    }
    std::string tail = "  Vector tau;\n";
    for (int i = 0; i < n_; ++i) {
      tail += "  tau[" + idx(i) + "] = " + t.ref(tau[static_cast<std::size_t>(i)]) + ";\n";
    }
    tail += "  return tau;\n}\n\n";
    std::vector<std::string> used = {"config"};
    if (use_qd) {
      used.emplace_back("qd");
    }
    if (use_qdd) {
      used.emplace_back("qdd");
    }
    function_of_q(out, doc, "Vector", name, params, args, body(t, tail, use_gravity ? gravity_used(used) : used));
  }

  const RobotModel& model_;
  const CodegenOptions& options_;
  int n_;
  std::ostringstream source_;  // the out-of-line definitions
  std::vector<Sym> c_, s_, q_;
};

}  // namespace

CodegenResult generate_robot_header(const RobotModel& model, const CodegenOptions& options) {
  return Generator(model, options).run();
}

}  // namespace bondc::robot
