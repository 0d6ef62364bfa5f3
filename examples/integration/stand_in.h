#pragma once
/// @file
/// What the integration examples run against instead of a robot: a rigid
/// arm with the generated robot code's dynamics, and the checks every example
/// makes of its 1 kHz loop. Not part of an integration: the examples' SDK
/// shapes and their controller classes are what to copy.
///
/// The arm is (M(q) + B) q'' + c(q, q') + g(q) = tau, integrated by
/// semi-implicit Euler at the control period, with the torque held over the
/// period (what a robot's drives do with a 1 kHz command). B is the rotors'
/// inertia reflected through the gears, 0.1 kg m^2 per joint: without it a
/// light wrist link would make any joint damping unstable at 1 kHz, as it
/// would not on a geared arm. A robot that compensates its own gravity
/// (Franka's torque interface, KUKA FRI's torque mode) is the same arm
/// without g(q).
///
/// run_stand_in() runs the loop: each cycle reads the arm, injects a NaN
/// into one measured joint position at one cycle (a sensor or bus fault),
/// lets the example's SDK-shaped code compute the command and applies it.
/// It checks that every command is finite and within the controller's
/// torque limits, that the hold pulls the perturbed arm back (the
/// controller's storage falls), that the faulty cycle is flagged and holds
/// the last command, and that the loop allocates nothing. The program's
/// exit status says whether all held.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Core>

// The tests' counter of heap allocations (tests/support/), which the
// examples are linked with so that the loop can be checked to make none.
#include "allocation_counter.h"

namespace stand_in {

/// The rigid arm of N joints; the functions are the generated robot code's
/// (bondc_robot_<robot>.h).
template <int N>
class Arm {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  struct Dynamics {
    Matrix (*mass_matrix)(const Vector& q) noexcept;
    Vector (*coriolis_torques)(const Vector& q, const Vector& qd) noexcept;
    /// Null for a robot that compensates its own gravity.
    Vector (*gravity_torques)(const Vector& q, const Eigen::Vector3d& gravity) noexcept;
  };

  Arm(const Dynamics& dynamics, const Vector& q) : dynamics_(dynamics), q_(q), qd_(Vector::Zero()) {}

  const Vector& q() const { return q_; }
  const Vector& qd() const { return qd_; }

  /// One period of dt with the torque tau held.
  void apply(const Vector& tau, double dt) {
    Vector rhs = tau - dynamics_.coriolis_torques(q_, qd_);
    if (dynamics_.gravity_torques != nullptr) rhs -= dynamics_.gravity_torques(q_, Eigen::Vector3d(0.0, 0.0, -9.81));
    const Matrix inertia = dynamics_.mass_matrix(q_) + kArmature * Matrix::Identity();
    qd_ += dt * Eigen::LDLT<Matrix>(inertia).solve(rhs);
    q_ += dt * qd_;
  }

 private:
  static constexpr double kArmature = 0.1;  // kg m^2
  Dynamics dynamics_;
  Vector q_, qd_;
};

/// What one cycle of an example's loop reports back to run_stand_in().
struct Outcome {
  bool faulted = false;  ///< the example saw the controller's kNonFiniteInput flag
  bool stopped = false;  ///< the example ended its loop (e.g. franka::MotionFinished)
  double storage = 0.0;  ///< the controller's storage (telemetry), J
};

/// The loop of the examples' main(): `cycles` cycles of `period` seconds
/// on `arm`, a NaN in joint 0's measured position at cycle `fault_cycle`.
/// `cycle(k, q, qd, tau)` is the example's SDK-shaped code: it reads q and
/// qd (the arm's state, in the controller's joint order), writes the
/// command tau and says what it saw. Returns the exit status: 0 when every
/// check holds.
template <int N, class Cycle>
int run_stand_in(const char* name, Arm<N>& arm, const std::array<double, std::size_t{N}>& torque_limits, int cycles,
                 int fault_cycle, double period, Cycle&& cycle) {
  using Vector = typename Arm<N>::Vector;
  int failures = 0;
  auto expect = [&](bool ok, int k, const char* what) {
    if (ok) return;
    if (failures++ < 5) std::printf("%s: cycle %d: %s\n", name, k, what);
  };
  Vector q, tau, last = Vector::Zero();
  double first_storage = 0.0, last_storage = 0.0;
  bool saw_fault = false;
  int k = 0;
  const long allocations = bondc::testing::allocation_count();
  for (; k < cycles; ++k) {
    q = arm.q();
    if (k == fault_cycle) q[0] = std::numeric_limits<double>::quiet_NaN();
    const Outcome outcome = cycle(k, q, arm.qd(), tau);
    expect(tau.allFinite(), k, "a non-finite torque command");
    for (int i = 0; i < N; ++i) expect(std::abs(tau[i]) <= torque_limits[i], k, "a command beyond the torque limit");
    if (k == fault_cycle) {
      saw_fault = outcome.faulted;
      expect(outcome.faulted, k, "the NaN measurement was not flagged");
      expect(tau == last, k, "the faulty cycle did not hold the last command");
    } else {
      expect(!outcome.faulted, k, "a fault flagged on a finite measurement");
      if (k == 1) first_storage = outcome.storage;
      last_storage = outcome.storage;
    }
    if (outcome.stopped) break;
    arm.apply(tau, period);
    last = tau;
  }
  expect(bondc::testing::allocation_count() == allocations, k, "the loop allocated on the heap");
  expect(saw_fault, k, "the loop never reached the faulty cycle");
  expect(last_storage < 0.5 * first_storage, k, "the controller's storage did not halve: the hold does not act");
  std::printf("%s: %d cycles, storage %.3g J -> %.3g J, last command held on the NaN: %s; %s\n", name, k,
              first_storage, last_storage, saw_fault ? "yes" : "no", failures == 0 ? "ok" : "FAILED");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

}  // namespace stand_in
