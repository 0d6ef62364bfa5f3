#pragma once
/// @file
/// Derivation of a model's equations from its causal bond graph.
///
/// The junction structure (junctions, TF, GY, MTF, MGY) is linear in the
/// port variables of the elements around it. With every storage output
/// (co-energy z = dH/dx), resistor output v_R and external input u kept as a
/// symbol, each bond variable resolves, in causal order, to a linear
/// combination of those symbols with coefficients that may depend on states,
/// inputs and t (modulation). That map is the Dirac structure
///
///   [ x' ; r_in ; y ] = Phi(x, t) [ z ; v_R ; u ]                      (1)
///
/// from which the passivity check reads power continuity, and in which
/// closing the resistive ports with linear laws gives the port-Hamiltonian
/// form (van der Schaft and Jeltsema 2014, sec. 4.1):
///
///   x' = (J - R) dH/dx + (G - P) u,   y = (G + P)^T dH/dx + (M + S) u.    (2)
///
/// Closing every port with its law (z = dH/dx, v_R = phi(r_in), u = source
/// law) gives the explicit equations x' = f(t, x, u). Storage in derivative
/// causality and resistors that close an algebraic loop (or whose law cannot
/// be inverted symbolically) leave a DAE instead:
///
///   x' = f(t, x, x_d', w, u),   0 = g(t, x, x_d', w, u),                  (3)
///
/// with the derivatives x_d' of the dependent states and the torn loop
/// variables w as the algebraic unknowns.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <ginac/ginac.h>

#include "analysis/causality.h"
#include "ir/graph.h"
#include "support/diagnostics.h"
#include "symbolic/sparse_matrix.h"
#include "symbolic/symbols.h"

namespace bondc::equations {

/// One scalar state component.
struct StateVar {
  GiNaC::realsymbol x;   ///< the state ("spring_x")
  GiNaC::realsymbol z;   ///< its co-energy dH/dx as a symbol ("dH_spring_x")
  GiNaC::ex dH;          ///< dH/dx, differentiated symbolically
  int element = -1;
  int component = 0;
  Unit unit;
  double initial = 0.0;  ///< SI
  /// False for storage in derivative causality: the state then follows
  /// the others through a constraint of (3).
  bool independent = true;
  GiNaC::realsymbol xdot;  ///< the derivative, as an unknown of (3) (dependent states)
};

/// A source or a top-level port: where the environment supplies energy.
struct ExternalPort {
  int element = -1;
  std::string name;
  int dim = 1;
  /// True when the environment imposes the effort (Se, a port receiving
  /// effort); the conjugate output y is then the flow.
  bool effort_in = true;
  std::vector<GiNaC::realsymbol> u;  ///< the imposed variable in (1), one per component
  std::vector<GiNaC::ex> value;      ///< its value: the source law, or u itself for a port
  std::vector<GiNaC::ex> y;          ///< the conjugate variable, explicit
  GiNaC::ex power;                   ///< power supplied to the model, u^T y, explicit
  Unit effort_unit, flow_unit;
  /// For sources: whether the law depends on states (an internal feedback,
  /// which the passivity check flags); ports never do.
  bool state_modulated = false;
  /// A controller element's port (a CartesianSpring, a GravityCompensation):
  /// storage whose energy is a function of the robot's configuration, not
  /// the environment (Equations::controllers has its terms).
  bool controller = false;
};

struct ResistorPort {
  int element = -1;
  bool sets_effort = true;  ///< the resistor imposes the effort (receives the flow)
  /// True when its output is an algebraic unknown of (3): it closes an
  /// algebraic loop, or its law could not be inverted symbolically.
  bool torn = false;
  std::vector<GiNaC::realsymbol> v;  ///< its output in (1), one per component
  std::vector<GiNaC::ex> e, f;       ///< its port effort and flow, explicit (power into it: e^T f)
};

/// An energy tank (Duindam and Stramigioli 2004) guarding storage whose
/// energy is modulated in time. The guarded energies see an effective time
/// tau instead of t; the tank has state x_t and energy T = x_t^2 / 2. The
/// modulation power P_mod = sum of dH/dtau over the guarded storage is routed
/// through an MTF of modulus P_mod / x_t (per unit of tau'), so
///
///   tau' = s,   x_t' = -s P_mod / x_t,
///   s = clamp((T - T_min) / T_min, 0, 1) while P_mod > 0, else 1,
///
/// (the modulation slows down over the tank's last T_min joules and stops at
/// T_min; the ramp keeps the right-hand side continuous, so T >= T_min holds
/// for the numerical solution too), and H + T changes only through the ports
/// and the resistors. Above T_max
/// the tank stops absorbing (x_t' = 0 when P_mod < 0); the energy the
/// modulation then takes from the storage counts as dissipated.
struct Tank {
  int guard = -1;  ///< index into Graph::guards
  std::string name;
  GiNaC::realsymbol tau;  ///< effective time of the guarded storage, s
  GiNaC::realsymbol x;    ///< tank state, sqrt(J)
  GiNaC::ex P_mod;        ///< dH/dtau of the guarded storage, W per unit tau'
  double x0 = 0.0, T_min = 0.0, T_max = 0.0;
  std::vector<int> guarded;  ///< storage elements it pays for
  /// Why code cannot be generated for this tank (empty when it can): this
  /// version pays for modulation by time only, not by inputs.
  std::string unsupported;
};

/// What a robot element (ir::Robot) contributes that the symbolic pipeline
/// does not derive: its energy and co-energies come from the robot's
/// generated kinematics and dynamics, so they enter (1)-(3) as symbols that
/// generated code evaluates first, from the state (q, p):
///
///   dH/dp = q' = M(q)^-1 p,   dH/dq = g(q) - dT/dq|_{q'},
///   H = 1/2 p^T q' + U_g(q),  J_b(q) of every frame port,
///
/// (the states' `z` symbols are dH/dq and dH/dp; their `dH` is the symbol).
struct RobotTerms {
  int robot = -1;  ///< index into Graph::robots
  GiNaC::realsymbol H;  ///< the robot's energy
  /// First index in Equations::states of q and of p (n components each).
  int q_state = -1, p_state = -1;
  struct FrameJacobian {
    int element = -1;   ///< the frame's MTF
    std::string frame;  ///< frame of the RobotModel
    GiNaC::matrix J;    ///< 6 x n symbols, the body Jacobian's entries
  };
  std::vector<FrameJacobian> frames;
  /// Reparametrised joints (ir::Robot::joint_coordinate): per joint, the
  /// URDF coordinate theta(q_i) and its first two derivatives in q_i, as
  /// expressions of the state; empty when every coordinate is the URDF's.
  /// The terms then follow from theta' = Phi q', Phi = diag(dtheta):
  ///   M_q = Phi M(theta) Phi,   dH/dq = Phi (g - dT/dtheta) - ddtheta q' (M theta'),
  ///   J_b,q = J_b(theta) Phi.
  std::vector<GiNaC::ex> theta, dtheta, ddtheta;
  /// The torque the model's other elements apply at the joint port, per
  /// joint: the sum of the efforts of the joint junction's bonds other than
  /// the robot's own storage and damper, each signed as power into the
  /// robot, in the bond effort symbols that Equations::program computes.
  /// In a controller model this is the controller's command tau.
  std::vector<GiNaC::ex> applied_torque;
};

/// A controller element (ir::ControllerKind): its law is a runtime kernel of
/// bondc/control evaluated at the robot's configuration, so its port
/// variable enters (1)-(3) as symbols that generated code computes first:
///
///   CartesianSpring:      e = -F^imp(0_H_b(q), 0_H_e(t))   (eq. D.7, D.14), energy U;
///   CartesianDamper:      e = B(q) f, B from eq. (3.34)-(3.35);
///   GravityCompensation:  e = g(q), energy -U_g(q);
///   JointSpring:          e = -K (q - q_rest), energy 1/2 (q - q_rest)^T K (q - q_rest);
///   NullspaceDamper:      e = B(q) f, B = beta_ns U_0 U_0^T (eqs. 3.38-3.40);
///   EnergyBudget:         e = rho K* (q* - q) out of the element (eqs. 4.12-4.14), and
///                         the robot's springs scaled by kappa, dampers by sqrt(kappa).
///
/// A shaped CartesianSpring (impedance shaping, sec. 3.4) has the same
/// terms with the stiffness its guard admitted (K' = K^pre' when held).
///
/// (efforts in the bond's orientation; a spring's effort is the wrench the
/// robot exerts on it, so its port power is dU/dt at a fixed equilibrium).
struct ControllerTerms {
  int element = -1;
  ir::ControllerKind kind = ir::ControllerKind::kNone;
  int robot = -1;  ///< index into Graph::robots
  int frame = -1;  ///< the frame MTF (Cartesian elements), -1 otherwise
  int spring = -1; ///< a damper's spring, a projection's or decoupling's task spring (index into Equations::controllers)
  /// A shaped spring's next higher-priority spring (index into
  /// Equations::controllers), -1 for an unshaped one (ir::Element::shaped_under).
  int shaped_under = -1;
  /// A shaped spring's guard (index into Graph::guards), -1 for none.
  int guard = -1;
  /// The effort symbols (springs, gravity compensation) in the bond's
  /// orientation, and the sign that orientation adds to the kernel's value.
  std::vector<GiNaC::realsymbol> effort;
  int sign = 1;
  /// Stored energy (springs: U; gravity compensation: -U_g), J.
  GiNaC::realsymbol energy;
  /// A CartesianDamper's 6x6 (a NullspaceDamper's n x n) matrix B,
  /// symmetric: B(i,j) and B(j,i) are one symbol (GiNaC's default 1x1 zero
  /// for the other kinds).
  GiNaC::matrix B;
  /// A NullspaceProjection's n x n projector N(q) of eq. (3.15), or a
  /// DynamicDecoupling's 6x6 Lambda(q) Lambda_d^-1 (sec. 3.5): the modulus
  /// of the MTF, one symbol per entry (1x1 zero for the other kinds).
  GiNaC::matrix N;
  /// The element's fields, lowered: three values each, one per joint for a
  /// JointSpring (a scalar fills them).
  std::vector<std::pair<std::string, std::vector<GiNaC::ex>>> fields;
  /// A spring whose equilibrium position reads t.
  bool moving = false;

  const std::vector<GiNaC::ex>* field(const std::string& name) const {
    for (const auto& [n, v] : fields)
      if (n == name) return &v;
    return nullptr;
  }
  /// Whether the stiffness field `name` (K_p, K_eps) is present and not
  /// literally zero: the rows the spring's task acts on.
  bool acts(const std::string& name) const {
    const std::vector<GiNaC::ex>* K = field(name);
    return K && std::any_of(K->begin(), K->end(), [](const GiNaC::ex& k) { return !k.is_zero(); });
  }
};

/// One step of the causal evaluation of the bond graph: a bond variable,
/// a resistor's output or a source's value, from variables computed before.
struct Assignment {
  GiNaC::realsymbol target;
  GiNaC::ex value;
};

/// The port-Hamiltonian form (2) when every resistor law is linear.
/// Sparse: a multibond's components are related one by one.
struct PhForm {
  symbolic::SparseMatrix J, R, G, P, M, S;
};

struct Equations {
  std::string model;
  std::vector<StateVar> states;
  GiNaC::ex H;  ///< total stored energy
  std::vector<ExternalPort> ports;
  std::vector<ResistorPort> resistors;
  /// Energy tanks; their (tau, x_t) follow the storage states in the
  /// generated state vector, and H above excludes their energy.
  std::vector<Tank> tanks;
  /// Robot elements, whose terms generated code takes from the robot's
  /// kinematics and dynamics.
  std::vector<RobotTerms> robots;
  /// Controller elements, whose terms generated code takes from the
  /// controller kernels.
  std::vector<ControllerTerms> controllers;
  /// The controller element of `element`, nullptr for others.
  const ControllerTerms* controller_of(int element) const {
    for (const ControllerTerms& c : controllers)
      if (c.element == element) return &c;
    return nullptr;
  }

  /// Explicit right-hand sides, one per state; for a dependent state its
  /// derivative unknown `xdot`.
  std::vector<GiNaC::ex> xdot;
  /// For explicit models: x' in terms of the co-energies z (the states'
  /// `z` symbols), the sources and the parameters, i.e. (2) with the ports
  /// closed but dH/dx not substituted. Generated code computes dH/dx once and
  /// then these, as a hand-written model would. Empty for a DAE.
  std::vector<GiNaC::ex> xdot_of_coenergy;
  /// Algebraic unknowns of (3) besides the dependent states' derivatives.
  std::vector<GiNaC::realsymbol> w;
  /// Residuals 0 = g of (3), with the reason for each: first one per
  /// algebraic unknown in `w` (in its order), then one per dependent state
  /// (in state order). Expressions are kept expanded (not normal()): GiNaC's
  /// rational normal form depends on its hash order, which varies between
  /// runs, and bondc's outputs must not.
  std::vector<GiNaC::ex> residuals;
  std::vector<std::string> residual_reasons;
  bool is_dae() const { return !residuals.empty(); }

  GiNaC::ex dissipated_power;  ///< sum of e^T f over resistors, explicit

  /// The junction structure evaluated the way the causal strokes read, one
  /// bond variable at a time, in dependency order: bond efforts and flows,
  /// the outputs of the (untorn) resistors, the values of the sources. The
  /// inputs are the states, their co-energies, parameters, inputs, t and the
  /// robot and controller terms. Generated controllers evaluate the part of
  /// it their torque needs: a few small products per bond instead of the
  /// expanded closed form.
  std::vector<Assignment> program;

  /// The Dirac structure (1), sign-adjusted so that power continuity means
  /// Psi + Psi^T = 0: rows and columns are [z ; v_R ; u] in that order.
  /// Sparse: its nonzeros grow with the bonds, not their square.
  symbolic::SparseMatrix psi;
  std::vector<std::string> psi_labels;

  std::optional<PhForm> ph;  ///< nullopt when a resistor law is nonlinear
  std::string ph_missing_reason;
};

/// Derives the equations of a causally complete graph. Problems (a law with
/// the wrong shape, ...) are reported as errors; returns nullopt then.
std::optional<Equations> derive_equations(const ir::Graph& graph, const Causality& causality,
                                          const symbolic::Symbols& symbols, DiagnosticEngine& diags);

}  // namespace bondc::equations
