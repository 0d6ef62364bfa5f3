// The generated controllers of models/bondgraphs/controllers against the
// hand-written superposition of eqs. (3.57) and (3.62)
// (bondc/experiments/superposition_standin.h, written from the dissertation
// on world-aligned Jacobians): the same torque at random states, the
// telemetry's storage rate against a finite difference of the storage, the
// defined output for non-finite inputs, and the torque limits.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "bondc/control/joint_pd_gravity.h"
#include "bondc/control/trajectory_circle.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/iiwa14_model.h"
#include "bondc/experiments/superposition_standin.h"
#include "bondc/experiments/trajectory_start.h"
#include "controller_samples.h"
#include "ch3_circle_superposition.h"
#include "ch3_line_superposition.h"
#include "joint_impedance.h"
#include "joint_impedance_limited.h"

namespace bondc {
namespace {

using experiments::Iiwa14Model;
using Vector = Iiwa14Model::Vector;
namespace iiwa = robots::iiwa14;
using test::circle_q0;
using test::line_q0;
using test::Sampler;
using test::scientific;
using experiments::starting_at;

bool flagged(double flags, control::Flag f) {
  return (static_cast<std::uint32_t>(flags) & static_cast<std::uint32_t>(f)) != 0u;
}

// Both controllers at 300 random states near q0, t in [0, t_max].
template <class Generated, class Standin>
void expect_same_torque(Generated& generated, Standin& standin, const Vector& q0, double t_max) {
  Sampler s(2026u);
  double worst = 0.0;
  int clamped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector q = s.near(q0, 0.4), qd = s.velocity();
    const double t = s.uniform(0.0, t_max);
    Vector tau_g, tau_h;
    typename Generated::Telemetry tm;
    generated.step(t, q, qd, tau_g, &tm);
    standin.step(t, q, qd, tau_h);
    ASSERT_TRUE(tau_g.allFinite());
    // Both cap the task mass where the mobility vanishes (100 kg in the
    // kernel, 1e4 kg in the stand-in): the elbow point, on joint 3's axis,
    // cannot move along one direction at all, so the cap acts at every
    // sample, on a direction the Jacobian does not reach.
    clamped += flagged(tm.flags, control::Flag::kClamped) ? 1 : 0;
    worst = std::max(worst, (tau_g - tau_h).norm() / tau_h.norm());
  }
  // The stand-in's elbow Jacobian is a central difference (rounding about
  // 1e-10 m/rad), the generated controller's is exact.
  EXPECT_LT(worst, 1e-9);  // measured: 2e-11 (line), 5e-11 (circle)
  ::testing::Test::RecordProperty("worst_relative_torque_difference", scientific(worst));
  ::testing::Test::RecordProperty("samples_with_a_capped_task_mass", std::to_string(clamped));
}

// Experiment 1: flange on the line, elbow held, joint damping; table F.1.
TEST(GeneratedController, LineSuperpositionMatchesHandWrittenEq357) {
  const Vector q0 = line_q0();
  const spatial::SE3 X0 = Iiwa14Model::flange_pose(q0);
  auto generated = starting_at<controllers::Ch3LineSuperposition>(q0);
  const experiments::SuperpositionGains gains{.k_flange = 1500.0, .zeta_flange = 0.8, .k_elbow = 500.0,
                                              .zeta_elbow = 0.8, .beta = 1.2};
  experiments::SuperpositionStandin<Iiwa14Model, control::LineTrajectory> standin(
      gains, control::LineTrajectory::experiment1(X0.p, X0.R), q0);
  expect_same_torque(generated, standin, q0, 20.0);
}

// Experiment 2: flange on the circle with its orientation held, elbow
// held, no joint damping; table F.2.
TEST(GeneratedController, CircleSuperpositionMatchesHandWrittenEq362) {
  const Vector q0 = circle_q0();
  const spatial::SE3 X0 = Iiwa14Model::flange_pose(q0);
  auto generated = starting_at<controllers::Ch3CircleSuperposition>(q0);
  const experiments::SuperpositionGains gains{.k_flange = 1500.0, .zeta_flange = 0.6, .k_elbow = 800.0,
                                              .zeta_elbow = 0.6, .k_rotation = 60.0, .zeta_rotation = 0.6,
                                              .beta = 0.0};
  experiments::SuperpositionStandin<Iiwa14Model, control::CircleTrajectory> standin(
      gains, control::CircleTrajectory::experiment2(X0.p, X0.R), q0);
  expect_same_torque(generated, standin, q0, 25.0);
}

// Joint impedance with gravity compensation against the runtime's
// hand-written PD-plus-gravity law (bondc/control/joint_pd_gravity.h).
TEST(GeneratedController, JointImpedanceMatchesPdPlusGravity) {
  controllers::JointImpedance generated;
  const Vector q_rest = (Vector() << 0.0, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0).finished();
  control::JointPdGravity<7> reference(&iiwa::gravity_torques, Vector::Constant(200.0), Vector::Constant(20.0), q_rest);
  Sampler s(2026u);
  double worst = 0.0, storage_error = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector q = s.near(q_rest, 1.0), qd = s.velocity();
    Vector tau_g, tau_h;
    controllers::JointImpedance::Telemetry tm;
    generated.step(0.0, q, qd, tau_g, &tm);
    reference.step(0.0, q, qd, tau_h);
    worst = std::max(worst, (tau_g - tau_h).norm() / tau_h.norm());
    storage_error = std::max(storage_error, std::abs(tm.U_hold - 100.0 * (q - q_rest).squaredNorm()));
  }
  EXPECT_LT(worst, 1e-13);
  EXPECT_LT(storage_error, 1e-10);
  RecordProperty("worst_relative_torque_difference", scientific(worst));
}

// The limited joint impedance: within its limits the torque of the
// unlimited one; beyond them clamped to the URDF's effort limits, its change
// to torque_rate_limit per second, and flagged either way.
TEST(GeneratedController, TorqueLimitsClampAndFlag) {
  using Limited = controllers::JointImpedanceLimited;
  EXPECT_EQ(Limited::kRobotName, "iiwa");
  EXPECT_EQ(Limited::kQ0[3], -1.2);
  EXPECT_EQ(Limited::kTorqueLimits[0], 320.0);
  EXPECT_EQ(Limited::kTorqueLimits[6], 40.0);
  const Vector q_rest = (Vector() << 0.0, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0).finished();
  const Vector far = q_rest + Vector::Constant(1.5);  // 300 N*m of spring torque per joint
  Limited::Telemetry tm;
  {
    controllers::JointImpedance free;
    Limited limited;
    Vector tau_free, tau;
    const Vector q = q_rest + Vector::Constant(0.01);
    free.step(0.0, q, Vector::Zero(), tau_free);
    limited.step(0.0, q, Vector::Zero(), tau, &tm);
    EXPECT_EQ(tau, tau_free);
    EXPECT_FALSE(flagged(tm.flags, control::Flag::kTorqueLimit));
  }
  {
    controllers::JointImpedance free;
    Limited limited;  // the first step: no rate limit yet
    Vector tau_free, tau;
    free.step(0.0, far, Vector::Zero(), tau_free);
    limited.step(0.0, far, Vector::Zero(), tau, &tm);
    EXPECT_TRUE(flagged(tm.flags, control::Flag::kTorqueLimit));
    int clamped = 0;
    for (int i = 0; i < 7; ++i) {
      const double limit = Limited::kTorqueLimits[std::size_t(i)];
      EXPECT_EQ(tau[i], std::clamp(tau_free[i], -limit, limit)) << i;
      clamped += std::abs(tau_free[i]) > limit ? 1 : 0;
    }
    EXPECT_GE(clamped, 3);  // joints 5 to 7 (110, 40, 40 N*m) at least
  }
  {
    Limited limited;
    Vector tau0, tau1, tau2;
    limited.step(0.0, q_rest, Vector::Zero(), tau0, &tm);
    EXPECT_FALSE(flagged(tm.flags, control::Flag::kTorqueLimit));
    limited.step(0.001, far, Vector::Zero(), tau1, &tm);  // at most 2000 N*m/s * 1 ms
    EXPECT_TRUE(flagged(tm.flags, control::Flag::kTorqueLimit));
    EXPECT_NEAR((tau1 - tau0).cwiseAbs().maxCoeff(), 2.0, 1e-12);
    // A non-finite input holds the last (limited) command.
    Vector bad = far;
    bad[2] = std::numeric_limits<double>::quiet_NaN();
    limited.step(0.002, bad, Vector::Zero(), tau2, &tm);
    EXPECT_EQ(tau2, tau1);
  }
}

// S' in the telemetry is dS/dt along the motion q(t) = q + qd t: a central
// difference of S (h = 1e-6 s) checks the springs' port power and a moving
// equilibrium's supply together.
template <class Controller>
double worst_storage_rate_error(const Vector& q0) {
  Controller c;
  Sampler s(2026u);
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector q = s.near(q0, 0.3), qd = s.velocity();
    const double t = s.uniform(0.1, 19.9), h = 1e-6;
    Vector tau;
    typename Controller::Telemetry at, ahead, behind;
    c.step(t, q, qd, tau, &at);
    c.step(t + h, q + h * qd, qd, tau, &ahead);
    c.step(t - h, q - h * qd, qd, tau, &behind);
    const double fd = (ahead.storage - behind.storage) / (2.0 * h);
    worst = std::max(worst, std::abs(fd - at.storage_rate) / (1.0 + std::abs(at.storage_rate)));
  }
  return worst;
}

TEST(GeneratedController, StorageRateIsTheDerivativeOfTheStorage) {
  // Truncation O(h^2) and rounding eps S / h (S ~ 10 J): about 1e-8.
  const double circle = worst_storage_rate_error<controllers::Ch3CircleSuperposition>(circle_q0());
  const double joint = worst_storage_rate_error<controllers::JointImpedance>(circle_q0());
  EXPECT_LT(circle, 1e-6);
  EXPECT_LT(joint, 1e-6);
  RecordProperty("worst_storage_rate_error_circle", scientific(circle));
  RecordProperty("worst_storage_rate_error_joint_impedance", scientific(joint));
}

// A NaN or Inf input holds the last finite torque and raises the flag.
TEST(GeneratedController, NonFiniteInputHoldsTheLastTorque) {
  controllers::Ch3LineSuperposition c;
  const Vector q0 = line_q0();
  Vector tau0, tau;
  controllers::Ch3LineSuperposition::Telemetry tm;
  c.step(0.0, q0, Vector::Zero(), tau0, &tm);
  ASSERT_TRUE(tau0.allFinite());
  EXPECT_FALSE(flagged(tm.flags, control::Flag::kNonFiniteInput));
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    Vector q = q0, qd = Vector::Zero();
    q[3] = bad;
    c.step(0.005, q, qd, tau, &tm);
    EXPECT_EQ(tau, tau0);
    EXPECT_TRUE(flagged(tm.flags, control::Flag::kNonFiniteInput));
    qd[1] = bad;
    c.step(0.005, q0, qd, tau, &tm);
    EXPECT_EQ(tau, tau0);
    c.step(bad, q0, Vector::Zero(), tau, &tm);
    EXPECT_EQ(tau, tau0);
  }
  // Before any finite step, the held torque is zero.
  controllers::Ch3LineSuperposition fresh;
  Vector q = q0;
  q[0] = std::numeric_limits<double>::quiet_NaN();
  fresh.step(0.0, q, Vector::Zero(), tau, nullptr);
  EXPECT_TRUE(tau.isZero(0.0));
}

// At q0, at rest, at t = 0: both springs at their equilibria, so the
// command is the gravity compensation alone.
TEST(GeneratedController, AtTheEquilibriumOnlyGravityIsCompensated) {
  controllers::Ch3LineSuperposition c;
  const Vector q0 = line_q0();
  Vector tau;
  controllers::Ch3LineSuperposition::Telemetry tm;
  c.step(0.0, q0, Vector::Zero(), tau, &tm);
  EXPECT_LT((tau - iiwa::gravity_torques(q0)).norm(), 1e-3);  // x0..z0 are given to 1e-6 m
  EXPECT_LT(tm.U_elbow, 1e-20);
  EXPECT_NEAR(tm.U_gravity, -iiwa::potential_energy(q0), 1e-12);
}

}  // namespace
}  // namespace bondc
