#pragma once
/// @file
/// The bond-graph IR: one flat graph per analysed model, with submodel
/// instances inlined (their elements keep a qualified name such as
/// `front.spring` and the index of the instance they came from, which the
/// diagram draws as a cluster). Later passes (units, causality, equations,
/// passivity, code generation) read and annotate this structure.

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ir/expr.h"
#include "support/boxed.h"
#include "support/huge_pages.h"
#include "support/source_manager.h"
#include "support/units.h"

namespace bondc::robot {
class RobotModel;
}

namespace bondc::ir {

enum class ElementKind { kSe, kSf, kC, kI, kR, kTF, kGY, kMTF, kMGY, kZero, kOne, kPort };

/// The spelling of a kind in the language ("Se", "0", "port").
const char* kind_name(ElementKind kind);
/// Parses a kind spelling; nullopt when `text` names no element kind.
std::optional<ElementKind> parse_kind(const std::string& text);

inline bool is_storage(ElementKind k) { return k == ElementKind::kC || k == ElementKind::kI; }
inline bool is_junction(ElementKind k) { return k == ElementKind::kZero || k == ElementKind::kOne; }
inline bool is_two_port(ElementKind k) {
  return k == ElementKind::kTF || k == ElementKind::kGY || k == ElementKind::kMTF || k == ElementKind::kMGY;
}
inline bool is_gyrator(ElementKind k) { return k == ElementKind::kGY || k == ElementKind::kMGY; }

/// A controller element of the library (docs/design.md, "Controller
/// elements"): an Se or R whose constitutive law a runtime kernel of
/// bondc/control computes from the robot's configuration, instead of an
/// expression of the element's own port variables.
enum class ControllerKind {
  kNone,
  /// Se[6] on a frame's twist: the wrench of the potential 1/2 dp^T K_p dp +
  /// 2 eps^T K_eps eps between the frame and an equilibrium (eq. 3.8, D.7,
  /// D.14); a storage whose energy is a function of q (and of t when the
  /// equilibrium moves).
  kCartesianSpring,
  /// R[6] on a frame's twist: e = B(q) f with B from eq. (3.34)-(3.35) for a
  /// named CartesianSpring's stiffness and the frame's task inertia.
  kCartesianDamper,
  /// Se[n] on a robot's joint port: the effort g(q), the gradient of minus
  /// the robot's gravitational energy.
  kGravityCompensation,
  /// Se[n] on a robot's joint port: the torque -K (q - q_rest) of the
  /// potential 1/2 (q - q_rest)^T K (q - q_rest), K diagonal.
  kJointSpring,
  /// MTF[n] between a robot's joint port (port 1) and a 1-junction of
  /// projected joint torques (port 2): f2 = f1, e1 = N(q) e2 with N the
  /// dynamically consistent nullspace projector of a CartesianSpring's task
  /// (eq. 3.13, 3.15). Not power continuous (sec. 3.2.2): e1^T f1 = e2^T N^T f1
  /// differs from e2^T f2.
  kNullspaceProjection,
  /// R[n] on a robot's joint port: e = beta_ns U_0 U_0^T f, the damping of
  /// the joint velocities that move no task, where U_0 spans the nullspace
  /// of B_q^su = sum of J^T B J over the robot's CartesianDampers (sec.
  /// 3.4.3, eqs. 3.36-3.40). With those dampers it makes B_q' of eq. (3.40).
  kNullspaceDamper,
  /// Se[n] on a robot's joint port: the energy budget of chapter 4 (sec.
  /// 4.3.3). It scales the robot's spring potentials by kappa and its
  /// dampers by sqrt(kappa) so that T + kappa U <= L_max (eqs. 4.8, 4.10),
  /// holds the trajectories' time while the budget is exceeded (eq. 4.11),
  /// and applies the torque rho K* (q* - q) of the joint potential U* of
  /// eqs. (4.12)-(4.13) while T > L_max.
  kEnergyBudget,
  /// MTF[6] between a robot frame's twist (port 1) and a 1-junction of the
  /// task's spring and damper (port 2): f2 = f1, e1 = Lambda(q) Lambda_d^-1 e2,
  /// the non-linear dynamic decoupling F^ = Lambda F of sec. 3.5 (Khatib
  /// 1987) with Lambda the task inertia on the rows of a CartesianSpring and
  /// Lambda_d = diag(task_mass I, task_inertia I) the inertia the task is to
  /// show. Not power continuous: e1^T f1 = e2^T Lambda_d^-1 Lambda f1.
  kDynamicDecoupling,
};
/// The controller elements that are MTFs whose modulus the runtime computes
/// from q each cycle (NullspaceProjection, DynamicDecoupling): f2 = f1 and
/// e1 = modulus e2, with the modulus's entries as symbols. Neither is power
/// continuous.
constexpr bool is_controller_mtf(ControllerKind kind) {
  return kind == ControllerKind::kNullspaceProjection || kind == ControllerKind::kDynamicDecoupling;
}
/// The spelling in the language ("CartesianSpring"); nullptr for kNone.
const char* controller_kind_name(ControllerKind kind);
/// Parses a controller element kind; nullopt when `text` names none.
std::optional<ControllerKind> parse_controller_kind(const std::string& text);

/// Which variable an element's law defines.
enum class LawKind {
  kNone,
  kEnergy,   // C, I: H(x), effort (C) or flow (I) is dH/dx
  kEffort,   // Se: e(t, ...); R: e = phi(f)
  kFlow,     // Sf: f(t, ...); R: f = psi(e)
  kModulus,  // TF, GY, MTF, MGY: r
};

/// Causality a top-level port imposes (the environment's side).
enum class PortCausality { kFree, kEffortIn, kFlowIn };

struct Param {
  std::string name;  ///< qualified: "front.k"
  Unit unit;
  double value = 0.0;  ///< SI
  /// The declared range `in [lower, upper]` (SI), which the passivity
  /// verifier assumes; unbounded when none is declared.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  /// False when no range is declared: the verifier then takes the
  /// parameter as fixed at its value (dsl/reference.md, 4.1).
  bool has_range = false;
  SourceRange range;
};

/// A parameter's declared range as diagnostics print it: "[-1, inf]".
std::string range_text(const Param& p);

struct Input {
  std::string name;
  Unit unit;
  SourceRange range;
};

struct State {
  std::string name;  ///< as declared, e.g. "x"
  Unit unit;
  std::vector<double> initial;  ///< one value per dimension, SI
  SourceRange range;
};

struct Element {
  ElementKind kind = ElementKind::kZero;
  std::string name;  ///< qualified
  SourceRange range;       ///< the whole declaration
  SourceRange name_range;  ///< the name, where notes point
  int dim = 0;             ///< multibond dimension (0 until inferred)
  int instance = -1;       ///< submodel instance it belongs to; -1 for the top model
  /// Bonds ending on this element, in port order. Two-ports: [p1, p2]
  /// (-1 while unconnected). One-port elements: at most one.
  std::vector<int> bonds;
  // Boxed, not std::optional: most elements of a large model (junctions,
  // resistors) have no state, junctions no law.
  Boxed<State> state;  ///< C and I
  LawKind law_kind = LawKind::kNone;
  Boxed<Expr> law;
  SourceRange law_range;
  PortCausality port_causality = PortCausality::kFree;  ///< kPort only
  /// C, I and a shaped CartesianSpring: the runtime guard (index into
  /// Graph::guards) named by the field `guard = NAME;`, -1 for none;
  /// `guard_range` is that field.
  int guard = -1;
  SourceRange guard_range;
  /// Effort units the element fixes itself, per port and per component
  /// (e.g. a robot frame's wrench: N, N, N, N*m, N*m, N*m); empty when the
  /// element's law fixes them. The unit checker pins the bonds to these.
  std::vector<std::vector<Unit>> port_effort_units;
  /// The robot (index into Graph::robots) this element is part of, -1 for
  /// none; its laws then come from the robot's kinematics and dynamics.
  int robot = -1;
  /// For a robot's frame MTF: the frame of the RobotModel whose body
  /// Jacobian J_b(q) is the modulus (f2 = J_b f1: joint velocities to the
  /// body twist (v, w); e1 = J_b^T e2: the wrench (f, m) to joint torques).
  std::string robot_frame;
  /// A controller element: its kind, and its fields by name (stiffnesses,
  /// equilibrium, damping ratios), each a list or scalar expression.
  ControllerKind controller = ControllerKind::kNone;
  std::vector<std::pair<std::string, Expr>> controller_fields;
  /// For a CartesianSpring and CartesianDamper: the frame MTF whose twist its
  /// bond carries; for a GravityCompensation: -1 (see `robot`).
  int controller_frame = -1;
  /// For a CartesianDamper: the CartesianSpring whose stiffness it is
  /// designed for; for a NullspaceProjection: the CartesianSpring whose
  /// task it projects out.
  int damped_spring = -1;
  /// For a CartesianSpring with `shaped_under = NAME;`: the CartesianSpring
  /// of the next higher-priority task, under whose tasks this one's
  /// stiffness is scaled by impedance shaping (sec. 3.4); -1 when unshaped.
  int shaped_under = -1;
  SourceRange shaped_under_range;

  /// The field `name` of a controller element, nullptr when absent.
  const Expr* controller_field(const std::string& field) const {
    for (const auto& [n, e] : controller_fields)
      if (n == field) return &e;
    return nullptr;
  }
};

/// The kind as the language spells it: "Se", "C", or a controller
/// element's kind ("CartesianSpring").
const char* display_kind(const Element& e);

/// A robot `robot NAME = urdf("FILE") { ... }`: one port-Hamiltonian element
/// with state (q, p) and energy H = 1/2 p^T M(q)^-1 p + U_g(q), elaborated
/// into a 1-junction on the joint velocities q' (the joint port, named NAME)
/// that joins a storage for q (effort dH/dq) and one for p (flow
/// dH/dp = q'), the URDF's viscous joint damping as an R, and one MTF per
/// frame port (docs/design.md, "The robot element").
struct Robot {
  std::string name;  ///< qualified
  /// The kinematic and inertial model, with the frames the model's bonds
  /// declare (a frame with an offset is added under its own name).
  std::shared_ptr<const robot::RobotModel> model;
  std::array<double, 3> gravity{0.0, 0.0, -9.81};  ///< world frame, m/s^2
  /// The command limits of generated controllers: a factor on the URDF's
  /// effort limits (0: none) and the largest change per second (inf: none).
  double torque_limit = 0.0;
  double torque_rate_limit = std::numeric_limits<double>::infinity();
  int junction = -1;   ///< the 1-junction on q'
  int q_storage = -1;  ///< C element with state q (its port_effort_units: the joint units)
  int p_storage = -1;  ///< I element with state p
  int damper = -1;     ///< R element, -1 without damping
  /// Per joint: the joint's URDF coordinate theta_i as a function of the
  /// robot's coordinate q_i (state of q_storage) for a reparametrised joint,
  /// e.g. theta = asin(s / l); empty for a joint whose coordinate is theta.
  std::vector<std::optional<Expr>> joint_coordinate;
  int instance = -1;
  SourceRange range;
};

/// What a guard does with the energy a modulation requests.
enum class GuardKind {
  /// An energy tank (Duindam and Stramigioli 2004): pays from its level,
  /// refills from dissipation.
  kTank,
  /// The hierarchical passivity check of sec. 3.4.6 (fig. 3.8): admits the
  /// stiffness increases of shaped springs only while the dampers'
  /// dissipation covers them, the lowest priority held back first.
  kPassivityCheck,
};

/// A runtime guard that pays for the modulation of the elements naming it
/// (`guard = NAME;`):
///  - `guard tank NAME { x0 = ...; T_min = ...; T_max = ...; }`: an energy
///    tank with state x_t and energy T = x_t^2/2 (docs/design.md, "Energy
///    tanks", gives the semantics code generation implements);
///  - `guard passivity_check NAME { budget_max = ...; }`: the hierarchical
///    passivity check, for shaped CartesianSprings only.
struct Guard {
  std::string name;  ///< qualified
  GuardKind kind = GuardKind::kTank;
  /// kPassivityCheck: dissipated energy kept for later increases, J (0: each
  /// period's dissipation pays only that period's increases, eq. 3.52).
  double budget_max = 0.0;
  double x0 = 0.0;     ///< initial tank state, sqrt(J)
  double T_min = 0.0;  ///< lower tank limit, J: below it modulation is suspended
  double T_max = 0.0;  ///< upper tank limit, J (may be inf): above it the tank stops absorbing
  int instance = -1;   ///< submodel instance it belongs to; -1 for the top model
  SourceRange range;       ///< the whole declaration
  SourceRange name_range;  ///< the name
};

/// A bond: positive power flows from `tail` to `head` (the half-arrow).
struct Bond {
  std::string name;  ///< as written, or "b<id>"
  int tail = -1;     ///< element index
  int head = -1;
  SourceRange range;
  int dim = 1;
  /// Inferred when every component has the same unit; flow unit is W / effort.
  /// Boxed: 8 bytes while unknown, as they are until the unit check.
  Boxed<Unit> effort_unit;
  Boxed<Unit> flow_unit;
  /// Inferred effort unit of each component (size dim when all are known,
  /// else empty); a multibond may mix units, as a twist (m/s, rad/s) does.
  std::vector<Unit> effort_units;
};

struct Instance {
  std::string name;   ///< qualified
  std::string model;  ///< the model it instantiates
  int parent = -1;
  SourceRange range;
};

struct Graph {
  std::string model;  ///< the analysed (top) model's name
  std::vector<Param> params;
  std::vector<Input> inputs;
  // The two tables that grow with the model: on huge pages when large.
  std::vector<Element, HugePageAllocator<Element>> elements;
  std::vector<Bond, HugePageAllocator<Bond>> bonds;
  std::vector<Instance> instances;
  std::vector<Guard> guards;
  std::vector<Robot> robots;

  /// The element at the other end of `bond` from `element`.
  int other_end(int bond, int element) const {
    return bonds[bond].tail == element ? bonds[bond].head : bonds[bond].tail;
  }
};

}  // namespace bondc::ir
