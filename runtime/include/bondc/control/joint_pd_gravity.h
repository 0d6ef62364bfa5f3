#pragma once
/// @file
/// Joint-space PD control with gravity compensation.

#include <Eigen/Core>

namespace bondc::control {

/// tau = Kp (q_d - q) - Kd qd + g(q): a joint-space spring-damper around q_d
/// plus compensation of the robot's gravity torques g(q) (eq. 3.1). With exact
/// compensation the closed loop is passive and q_d is its equilibrium; with a
/// gravity error dg(q) = g_true(q) - g(q) the equilibrium q* satisfies
/// Kp (q_d - q*) = -dg(q*), hence |q_d,i - q*_i| <= sup_q |dg_i(q)| / Kp_i.
///
/// `N` is the number of joints; `Gravity` is a generated gravity_torques
/// function. step() is noexcept and allocates nothing.
template <int N>
class JointPdGravity {
 public:
  /// Joint-space vector type (rad or m; N m or N).
  using Vector = Eigen::Matrix<double, N, 1>;
  /// A generated g(q) function.
  using Gravity = Vector (*)(const Vector&) noexcept;

  /// Stiffness `kp` (N m/rad), damping `kd` (N m s/rad), target `q_desired`.
  JointPdGravity(Gravity gravity, const Vector& kp, const Vector& kd,
                 const Vector& q_desired) noexcept
      : gravity_(gravity), kp_(kp), kd_(kd), q_desired_(q_desired) {}

  /// Computes the joint torques for time `t` (s, unused: the law is
  /// time-invariant) and joint state (q, qd).
  void step(double /*t*/, const Vector& q, const Vector& qd, Vector& tau) noexcept {
    tau = kp_.cwiseProduct(q_desired_ - q) - kd_.cwiseProduct(qd) + gravity_(q);
  }

  /// The target configuration.
  [[nodiscard]] const Vector& q_desired() const noexcept { return q_desired_; }

 private:
  Gravity gravity_;
  Vector kp_;
  Vector kd_;
  Vector q_desired_;
};

}  // namespace bondc::control
