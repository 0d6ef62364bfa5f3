// The energy budget of chapter 4 (eqs. 4.8-4.14) against the equations
// written out case by case, the bound on the scaled energy, the effective
// time and the stored configuration over random sequences, and the torque
// law on the iiwa.

#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/cartesian_impedance.h"
#include "bondc/control/energy_budget.h"
#include "bondc/spatial/skew.h"
#include "random_inputs.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;

// Eq. (4.10) in the order of its cases; for T > L_max the third case
// applies (the second would give a negative kappa, which the text rules out).
double direct_kappa(double T, double U_q, double U_x, double L_max) {
  const double L_c = T + U_q + U_x;  // eq. (4.8)
  if (T > L_max) {
    return 0.0;
  }
  if (L_c <= L_max) {
    return 1.0;
  }
  return (L_max - T) / (U_q + U_x);
}

TEST(EnergyBudget, KappaMatchesEquation410AndBoundsTheScaledEnergy) {
  Random rnd(71u);
  const double L_max = EnergyBudgetParams{}.L_max;
  int scaled = 0;
  for (int trial = 0; trial < 100000; ++trial) {
    const double T = rnd.uniform(0.0, 1.0);
    const double U_q = rnd.uniform(0.0, 1.0) < 0.5 ? 0.0 : rnd.uniform(0.0, 1.0);
    const double U_x = rnd.uniform(0.0, 2.0);
    const double kappa = energy_scaling(T, U_q + U_x, L_max);
    EXPECT_EQ(kappa, direct_kappa(T, U_q, U_x, L_max));
    ASSERT_GE(kappa, 0.0);
    ASSERT_LE(kappa, 1.0);
    if (T <= L_max) {
      // L_c of the scaled potentials, T + kappa U, never exceeds L_max (to
      // rounding: one ulp of each of two operations).
      ASSERT_LE(T + kappa * (U_q + U_x), L_max * (1.0 + 4e-16));
    }
    scaled += kappa > 0.0 && kappa < 1.0 ? 1 : 0;
  }
  EXPECT_GT(scaled, 10000);
}

TEST(EnergyBudget, RhoMatchesEquation413WithItsCap) {
  Random rnd(72u);
  const EnergyBudgetParams p;
  for (int trial = 0; trial < 10000; ++trial) {
    const double T = rnd.uniform(0.0, 2.0);
    const double U = rnd.uniform(0.0, 1.0);
    const double direct = T <= p.L_max ? 1.0 : std::min(p.rho_max, std::pow(p.Omega, T / (p.L_max + U)));
    EXPECT_EQ(joint_stiffening(T, U, p.L_max, p.Omega, p.rho_max), direct);
  }
  // At the collision instant U* = 0 and T just above L_max: rho ~ Omega.
  EXPECT_NEAR(joint_stiffening(p.L_max * (1 + 1e-12), 0.0, p.L_max, p.Omega, p.rho_max), p.Omega, 1e-9);
}

// A random run: effective time advances only within the budget (eq. 4.11);
// q* follows q while T <= L_max and is held from the first cycle with T >
// L_max until T returns under it (eq. 4.12).
TEST(EnergyBudget, EffectiveTimeAndStoredConfigurationOverARun) {
  Random rnd(73u);
  const EnergyBudgetParams p;
  iiwa::Vector q = rnd.iiwa_configuration();
  EnergyBudget<7> budget(q, p);
  const double t_s = 0.005;
  double t_eff = 0.0;
  bool colliding = false;
  iiwa::Vector q_star = q;
  int held = 0, collisions = 0;
  for (int k = 0; k < 20000; ++k) {
    q += rnd.matrix<7, 1>(0.01);
    const double T = rnd.uniform(0.0, 1.0) < 0.8 ? rnd.uniform(0.0, 0.4) : rnd.uniform(0.0, 1.0);
    const double U_x = rnd.uniform(0.0, 0.6);
    EXPECT_EQ(budget.effective_time(), t_eff);
    const EnergyBudgetStep<7> s = budget.update(T, 0.0, U_x, q, t_s);
    EXPECT_EQ(s.t_eff, t_eff);
    if (T + U_x <= p.L_max) {
      t_eff += t_s;
    } else {
      ++held;
      EXPECT_TRUE(s.flags.has(Flag::kBudgetExceeded));
    }
    if (T > p.L_max) {
      if (!colliding) {
        q_star = q;
        ++collisions;
      }
      colliding = true;
      EXPECT_TRUE(s.flags.has(Flag::kKineticOverBudget));
      EXPECT_NEAR(s.U_star, 0.5 * p.K_star * (q - q_star).squaredNorm(), 1e-15);
    } else {
      colliding = false;
      q_star = q;
      EXPECT_EQ(s.U_star, 0.0);
      EXPECT_EQ(s.rho, 1.0);
    }
    EXPECT_EQ(s.q_star, q_star);
    EXPECT_EQ(s.kappa, direct_kappa(T, 0.0, U_x, p.L_max));
  }
  EXPECT_NEAR(budget.effective_time(), t_eff, 1e-9);
  EXPECT_GT(held, 1000);
  EXPECT_GT(collisions, 100);
}

// Eq. (4.14) on the iiwa with the printed terms evaluated directly:
// J^T (kappa F) + kappa K_q dq - sqrt(kappa) B_q qd + rho K* (q* - q).
TEST(EnergyBudget, TorqueLawMatchesEquation414) {
  Random rnd(74u);
  for (int trial = 0; trial < 500; ++trial) {
    const iiwa::Vector q0 = rnd.iiwa_configuration();
    EnergyBudget<7> budget(q0);
    const iiwa::Vector q = q0 + rnd.matrix<7, 1>(0.05);
    const iiwa::Vector qd = rnd.matrix<7, 1>(0.5);
    const spatial::SE3 H = iiwa::pose_iiwa_link_ee(q);
    const spatial::SE3 He{H.R * rnd.rotation(0.3), H.p + rnd.vector(0.05)};
    const Eigen::Matrix3d Kp = 1500.0 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d Ke = 150.0 * Eigen::Matrix3d::Identity();
    const CartesianImpedance imp = cartesian_impedance(H, He, Kp, Ke);
    const iiwa::Vector q_e = q0 + rnd.matrix<7, 1>(0.1);
    const iiwa::Matrix Kq = rnd.spd<7>(1.0, 50.0);
    const iiwa::Matrix Bq = rnd.spd<7>(0.5, 20.0);
    const double T = 0.5 * qd.dot(iiwa::mass_matrix(q) * qd);
    const double U_q = 0.5 * (q_e - q).dot(Kq * (q_e - q));
    // A collision in one trial of three: T over the budget, q* stored first.
    if (trial % 3 == 0) {
      (void)budget.update(2.0 * 0.52, U_q, imp.energy(), q0, 0.005);
    }
    const EnergyBudgetStep<7> s = budget.update(T, U_q, imp.energy(), q, 0.005);
    const Eigen::MatrixXd J = iiwa::body_jacobian_iiwa_link_ee(q);
    const iiwa::Vector tau_pot = J.transpose() * imp.wrench.vector() + Kq * (q_e - q);
    const iiwa::Vector got = budget.torque(s, tau_pot, Bq * qd, q);
    const double kappa = direct_kappa(T, U_q, imp.energy(), 0.52);
    Eigen::VectorXd F(6);
    F << -kappa * Kp * imp.dp, spatial::skew(imp.dp) * kappa * Kp * imp.dp +
                                   2.0 * (imp.b_Q_e.w * Eigen::Matrix3d::Identity() - spatial::skew(imp.b_Q_e.xyz)).transpose() *
                                       kappa * Ke * imp.b_Q_e.xyz;
    // q* is q0 when this cycle continues the collision, else q (U* = 0).
    const iiwa::Vector q_star = trial % 3 == 0 && T > 0.52 ? q0 : q;
    const double U_star = 0.5 * 1.0 * (q - q_star).squaredNorm();
    const double rho = T > 0.52 ? std::min(1000.0, std::pow(40.0, T / (0.52 + U_star))) : 1.0;
    const Eigen::VectorXd direct = J.transpose() * F + kappa * Kq * (q_e - q) - std::sqrt(kappa) * Bq * qd +
                                   rho * 1.0 * (q_star - q);
    EXPECT_LT((got - direct).norm(), 1e-11 * (1.0 + direct.norm()));
  }
}

// The joint potential's torque is minus the gradient of rho U*, i.e. it
// restores q*: finite differences of rho 1/2 K* |q - q*|^2.
TEST(EnergyBudget, JointPotentialTorqueIsMinusItsGradient) {
  Random rnd(75u);
  const EnergyBudgetParams p;
  const iiwa::Vector q0 = rnd.iiwa_configuration();
  EnergyBudget<7> budget(q0, p);
  (void)budget.update(p.L_max * 1.5, 0.0, 0.0, q0, 0.005);  // collision at q0
  const iiwa::Vector q = q0 + rnd.matrix<7, 1>(0.1);
  const EnergyBudgetStep<7> s = budget.update(p.L_max * 1.5, 0.0, 0.0, q, 0.005);
  ASSERT_TRUE(s.flags.has(Flag::kKineticOverBudget));
  const iiwa::Vector tau = budget.torque(s, iiwa::Vector::Zero(), iiwa::Vector::Zero(), q);
  const double h = 1e-6;
  for (int i = 0; i < 7; ++i) {
    iiwa::Vector e = iiwa::Vector::Zero();
    e[i] = h;
    auto U = [&](const iiwa::Vector& x) { return s.rho * 0.5 * p.K_star * (x - s.q_star).squaredNorm(); };
    const double grad = (U(q + e) - U(q - e)) / (2 * h);  // exact for a quadratic up to rounding
    EXPECT_NEAR(tau[i], -grad, 1e-7 * (1.0 + std::abs(grad)));
  }
}

TEST(EnergyBudget, NonFiniteInputGivesZeroTorqueAndHoldsTime) {
  const iiwa::Vector q = iiwa::Vector::Constant(0.1);
  EnergyBudget<7> budget(q);
  const EnergyBudgetStep<7> s =
      budget.update(std::numeric_limits<double>::quiet_NaN(), 0.0, 0.1, q, 0.005);
  EXPECT_TRUE(s.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(budget.effective_time(), 0.0);
  EXPECT_EQ(budget.torque(s, iiwa::Vector::Ones(), iiwa::Vector::Ones(), q), iiwa::Vector::Zero());
  const EnergyBudgetStep<7> ok = budget.update(0.1, 0.0, 0.1, q, 0.005);
  iiwa::Vector bad = iiwa::Vector::Ones();
  bad[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(budget.torque(ok, bad, iiwa::Vector::Ones(), q), iiwa::Vector::Zero());
}

}  // namespace
}  // namespace bondc::control::test
