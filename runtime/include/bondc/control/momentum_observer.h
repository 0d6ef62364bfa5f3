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
/// `N` is the number of joints; the model functions are generated ones
/// (mass_matrix, gravity_torques, kinetic_energy_gradient = C^T qd).
template <int N>
class MomentumObserver {
 public:
  /// Joint-space vector (rad, rad/s, N m).
  using Vector = Eigen::Matrix<double, N, 1>;
  /// Joint-space matrix.
  using Matrix = Eigen::Matrix<double, N, N>;
  /// A generated M(q).
  using MassFn = Matrix (*)(const Vector&) noexcept;
  /// A generated g(q).
  using GravityFn = Vector (*)(const Vector&) noexcept;
  /// A generated C(q, qd)^T qd.
  using CoriolisTransposeFn = Vector (*)(const Vector&, const Vector&) noexcept;

  /// Observer gain `gain` (1/s, the same for every joint) at sample period
  /// `period` (s).
  MomentumObserver(MassFn mass, GravityFn gravity, CoriolisTransposeFn coriolis_transpose,
                   double gain, double period) noexcept
      : mass_(mass), gravity_(gravity), ct_(coriolis_transpose), gain_(gain), period_(period) {}

  /// Starts the observer at the state (q, qd): r = 0.
  void reset(const Vector& q, const Vector& qd) noexcept {
    p0_ = mass_(q) * qd;
    integral_.setZero();
    r_.setZero();
    beta_prev_ = ct_(q, qd) - gravity_(q);
  }

  /// Advances one period: (q, qd) is the state now, `tau_held` the joint
  /// torque applied since the previous sample. Returns the estimate of the
  /// external joint torque, N m.
  const Vector& update(const Vector& q, const Vector& qd, const Vector& tau_held) noexcept {
    const Vector beta = ct_(q, qd) - gravity_(q);
    integral_ += period_ * (tau_held + 0.5 * (beta + beta_prev_) + r_);
    beta_prev_ = beta;
    r_ = gain_ * (mass_(q) * qd - p0_ - integral_);
    return r_;
  }

  /// The current estimate, N m.
  [[nodiscard]] const Vector& estimate() const noexcept { return r_; }

 private:
  MassFn mass_;
  GravityFn gravity_;
  CoriolisTransposeFn ct_;
  double gain_;
  double period_;
  Vector p0_ = Vector::Zero();
  Vector integral_ = Vector::Zero();
  Vector r_ = Vector::Zero();
  Vector beta_prev_ = Vector::Zero();
};

}  // namespace bondc::control
