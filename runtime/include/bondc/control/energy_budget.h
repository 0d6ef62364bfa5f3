#pragma once
/// @file
/// The energy budget of chapter 4 (sec. 4.3.3): the controlled energy L_c,
/// the potential scaling kappa, the effective time, the joint potential U*
/// with its scaling rho, and the torque law (eqs. 4.8-4.14).

#include <cmath>

#include <Eigen/Core>

#include "bondc/control/flags.h"

namespace bondc::control {

/// The controller around the budget in appendix G.2 (the experiment of
/// sec. 4.3.4), as defaults for generated controllers.
namespace appendix_g2 {
/// Joint stiffness K_q (N m/rad, times I_7): no joint spring.
inline constexpr double kJointStiffness = 0.0;
/// Translational stiffness K_p (N/m, times I_3).
inline constexpr double kTranslationalStiffness = 1500.0;
/// Rotational stiffness K_eps (N m, times I_3).
inline constexpr double kRotationalStiffness = 150.0;
/// Damping ratio zeta of eq. (3.34).
inline constexpr double kDampingRatio = 0.8;
/// Nullspace damper beta^ns (N m s/rad).
inline constexpr double kNullspaceDamping = 0.5;
}  // namespace appendix_g2

/// Parameters of the budget, with the values of appendix G.2 as defaults.
struct EnergyBudgetParams {
  /// L_max (J): the budget, 0.52 J from ISO/TS 15066 for the hand (sec. 4.3.4).
  double L_max = 0.52;
  /// Omega >= 1 of eq. (4.13).
  double Omega = 40.0;
  /// K* (N m/rad, the same on every joint): stiffness of the joint potential
  /// of eq. (4.12), 1 in G.2.
  double K_star = 1.0;
  /// Upper bound on rho (not in the dissertation): eq. (4.13) grows
  /// exponentially with T / L_max, and rho K* must stay a stiffness the
  /// sampled controller can apply. 1000 keeps rho K* = 1000 N m/rad, a
  /// period of 2 pi sqrt(I / 1000) ~ 20 ms even for a distal link of
  /// I = 0.01 kg m^2, four periods of the 5 ms controller.
  double rho_max = 1000.0;
};

/// L_c = T + U(dq) + U(dp, eps) (eq. 4.8; gravity excluded, sec. 4.3.3).
[[nodiscard]] constexpr double controlled_energy(double T, double U_q, double U_x) noexcept {
  return T + U_q + U_x;
}

/// kappa of eq. (4.10): 1 within the budget, (L_max - T) / U when the
/// potentials U = U(dq) + U(dp, eps) push L_c over it, 0 when the kinetic
/// energy T alone exceeds it. Then T + kappa U <= L_max whenever T <= L_max.
/// (U > 0 in the middle case, since T <= L_max < T + U, so the division is
/// safe.)
[[nodiscard]] constexpr double energy_scaling(double T, double U, double L_max) noexcept {
  if (T > L_max) {
    return 0.0;
  }
  if (T + U <= L_max) {
    return 1.0;
  }
  return (L_max - T) / U;
}

/// rho of eq. (4.13): 1 within the budget, Omega^(T / (L_max + U*)) when
/// the kinetic energy exceeds it (our copy of the dissertation prints the
/// exponent garbled; see docs/design.md), capped at `rho_max`.
[[nodiscard]] inline double joint_stiffening(double T, double U_star, double L_max, double Omega,
                                             double rho_max) noexcept {
  if (T <= L_max) {
    return 1.0;
  }
  const double rho = std::pow(Omega, T / (L_max + U_star));
  return rho < rho_max ? rho : rho_max;
}

/// What one cycle of the budget computed.
template <int N>
struct EnergyBudgetStep {
  /// L_c (J, eq. 4.8) of the unscaled potentials.
  double L_c = 0.0;
  /// kappa in [0, 1] (eq. 4.10).
  double kappa = 0.0;
  /// rho >= 1 (eq. 4.13).
  double rho = 1.0;
  /// U*(dq) (J, eq. 4.12).
  double U_star = 0.0;
  /// The effective time used this cycle (s), before the update of eq. (4.11).
  double t_eff = 0.0;
  /// The stored configuration q* (rad).
  Eigen::Matrix<double, N, 1> q_star = Eigen::Matrix<double, N, 1>::Zero();
  /// kBudgetExceeded (kappa < 1, t_eff held), kKineticOverBudget (T >
  /// L_max: q* stored, U* active), kClamped (a negative energy read as 0, or
  /// rho capped), kNonFiniteInput (kappa 0, rho 1, U* 0, t_eff and q* held).
  Flags flags;
};

/// The stateful part of the budget: effective time (eq. 4.11) and the
/// configuration q* of the collision instant (eq. 4.12). `N` joints.
template <int N>
class EnergyBudget {
 public:
  /// Joint-space vector.
  using Vector = Eigen::Matrix<double, N, 1>;

  /// A budget starting at effective time `t_eff0` (s) with q* = `q0`.
  explicit EnergyBudget(const Vector& q0, const EnergyBudgetParams& params = {}, double t_eff0 = 0.0) noexcept
      : params_(params), q_star_(q0.allFinite() ? q0 : Vector::Zero()), t_eff_(t_eff0) {}

  /// The effective time (s) at which to evaluate the equilibrium
  /// trajectory this cycle.
  [[nodiscard]] double effective_time() const noexcept { return t_eff_; }

  /// Evaluates eqs. (4.8)-(4.13) for kinetic energy `T` = 1/2 qd^T M qd,
  /// joint potential `U_q` = U(dq) (eq. 4.3) and Cartesian potential `U_x` =
  /// U(dp, eps) (eq. 4.4), all in J, at configuration `q`, then advances the
  /// effective time by the period `t_s` (s) unless L_c > L_max (eq. 4.11).
  EnergyBudgetStep<N> update(double T, double U_q, double U_x, const Vector& q, double t_s) noexcept {
    EnergyBudgetStep<N> out;
    out.t_eff = t_eff_;
    if (!std::isfinite(T) || !std::isfinite(U_q) || !std::isfinite(U_x) || !q.allFinite() || !std::isfinite(t_s)) {
      out.flags = Flag::kNonFiniteInput;
      out.q_star = q_star_;
      return out;
    }
    if (T < 0.0 || U_q < 0.0 || U_x < 0.0) {
      out.flags |= Flag::kClamped;
      T = T < 0.0 ? 0.0 : T;
      U_q = U_q < 0.0 ? 0.0 : U_q;
      U_x = U_x < 0.0 ? 0.0 : U_x;
    }
    const double L_max = params_.L_max;
    out.L_c = controlled_energy(T, U_q, U_x);                 // eq. (4.8)
    out.kappa = energy_scaling(T, U_q + U_x, L_max);          // eq. (4.10)
    if (T > L_max) {                                          // eq. (4.12)
      if (!colliding_) {
        q_star_ = q;  // the collision instant
        colliding_ = true;
      }
      out.U_star = 0.5 * params_.K_star * (q - q_star_).squaredNorm();
      out.flags |= Flag::kKineticOverBudget;
    } else {
      colliding_ = false;
      q_star_ = q;  // q* = q while T <= L_max, so U* = 0
    }
    out.q_star = q_star_;
    const double rho_raw = T > L_max ? std::pow(params_.Omega, T / (L_max + out.U_star)) : 1.0;
    out.rho = joint_stiffening(T, out.U_star, L_max, params_.Omega, params_.rho_max);  // eq. (4.13)
    if (out.rho < rho_raw) {
      out.flags |= Flag::kClamped;
    }
    if (out.L_c > L_max) {
      out.flags |= Flag::kBudgetExceeded;
    } else if (t_s > 0.0) {
      t_eff_ += t_s;  // eq. (4.11)
    }
    return out;
  }

  /// The torque law of eq. (4.14):
  ///   tau = kappa (J^T F + K_q dq) - sqrt(kappa) B_q qd + rho K* (q* - q)
  /// from the unscaled potential torque `tau_potential` = J^T F^imp + K_q dq
  /// and the damping torque `tau_damping` = B_q qd (subtracted). The joint
  /// potential's torque is minus its gradient, K* (q* - q): the printed sign
  /// with dq = q - q* would push away from q* (docs/design.md). A non-finite
  /// input or a step flagged kNonFiniteInput gives zero torque.
  [[nodiscard]] Vector torque(const EnergyBudgetStep<N>& step, const Vector& tau_potential,
                              const Vector& tau_damping, const Vector& q) const noexcept {
    if (step.flags.has(Flag::kNonFiniteInput) || !tau_potential.allFinite() || !tau_damping.allFinite() ||
        !q.allFinite() || !std::isfinite(step.kappa) || !std::isfinite(step.rho)) {
      return Vector::Zero();
    }
    const double kappa = step.kappa < 0.0 ? 0.0 : (step.kappa > 1.0 ? 1.0 : step.kappa);
    return kappa * tau_potential - std::sqrt(kappa) * tau_damping +
           (step.rho * params_.K_star) * (step.q_star - q);
  }

  /// The parameters.
  [[nodiscard]] const EnergyBudgetParams& params() const noexcept { return params_; }

 private:
  EnergyBudgetParams params_;
  Vector q_star_;
  double t_eff_;
  bool colliding_ = false;
};

}  // namespace bondc::control
