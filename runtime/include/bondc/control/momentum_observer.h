#pragma once
/// @file
/// External joint torque estimation by the generalised-momentum observer
/// (De Luca and Mattone 2003; Haddadin, De Luca and Albu-Schaeffer 2017),
/// sampled at the controller period.

#include <Eigen/Core>

namespace bondc::control {

/// With p = M(q) qd the robot's generalised momentum obeys
///   p' = tau + tau_ext - g(q) + C(q, qd)^T qd
/// (eq. 3.1 and the skew symmetry of M' - 2C). The residual
///   r(t) = K_O ( p(t) - p(0) - int_0^t (tau + C^T qd - g + r) ds )
/// satisfies r' = K_O (tau_ext - r): a first-order low-pass estimate of the
/// external torque with bandwidth K_O (1/s), needing neither accelerations
/// nor external sensors, only the commanded (on the robot: the measured)
/// joint torque and the model.
///
/// Sampled form at period T: the commanded torque is held over each period,
/// so its integral is exact (tau_{k-1} T); C^T qd - g is integrated by the
/// trapezoidal rule and r at the previous sample (explicit), which is stable
/// for K_O T < 2 (a pole at 1 - K_O T). noexcept, no allocation.
///
/// `N` is the number of joints (Eigen::Dynamic: given at construction). The
/// observer takes the model's values, not the model: at each sample the
/// caller evaluates the momentum p = M(q) qd and beta = C(q, qd)^T qd - g(q)
/// with whatever model the robot has (generated code: mass_matrix,
/// kinetic_energy_gradient = C^T qd, gravity_torques; or a reference plant).
template <int N>
class MomentumObserver {
 public:
  /// Joint-space vector (rad, rad/s, N m).
  using Vector = Eigen::Matrix<double, N, 1>;

  /// Observer gain `gain` (1/s, the same for every joint) at sample period
  /// `period` (s), for `dof` joints.
  MomentumObserver(double gain, double period, Eigen::Index dof = N)
      : gain_(gain),
        period_(period),
        p0_(Vector::Zero(dof)),
        integral_(Vector::Zero(dof)),
        r_(Vector::Zero(dof)),
        beta_prev_(Vector::Zero(dof)) {}

  /// Starts the observer at a state with momentum `momentum` and
  /// `beta` = C^T qd - g there: r = 0.
  void reset(const Vector& momentum, const Vector& beta) noexcept {
    p0_ = momentum;
    integral_.setZero();
    r_.setZero();
    beta_prev_ = beta;
  }

  /// Advances one period: `momentum` and `beta` at the state now,
  /// `tau_held` the joint torque applied since the previous sample. Returns
  /// the estimate of the external joint torque, N m.
  const Vector& update(const Vector& momentum, const Vector& beta, const Vector& tau_held) noexcept {
    integral_ += period_ * (tau_held + 0.5 * (beta + beta_prev_) + r_);
    beta_prev_ = beta;
    r_ = gain_ * (momentum - p0_ - integral_);
    return r_;
  }

  /// The current estimate, N m.
  [[nodiscard]] const Vector& estimate() const noexcept { return r_; }

 private:
  double gain_;
  double period_;
  Vector p0_;
  Vector integral_;
  Vector r_;
  Vector beta_prev_;
};

}  // namespace bondc::control
