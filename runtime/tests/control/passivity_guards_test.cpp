// The hierarchical passivity check (sec. 3.4.6, fig. 3.8) and the energy
// tank: decisions against a direct formulation of the rule, and the energy
// bounds over long random sequences.

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/energy_tank.h"
#include "bondc/control/hierarchical_passivity_check.h"
#include "bondc/control/tank_guarded_stiffness.h"
#include "random_inputs.h"

namespace bondc::control::test {
namespace {

constexpr std::size_t kS = 4;  // task 2 (p, eps) and task 3 (p, eps)
const std::array<SpringKind, kS> kKinds = {SpringKind::kTranslational, SpringKind::kRotational,
                                           SpringKind::kTranslational, SpringKind::kRotational};

// Fig. 3.8 read as a search, with the held increase cut back only as far as
// needed: the increases (in priority order) are admitted in full along the
// longest prefix whose sum, with all decreases, is covered by what is
// available; the next one gets the part the rest covers, the others none.
std::vector<double> direct_fractions(const std::vector<double>& requests, double available) {
  std::vector<double> fraction(requests.size(), 1.0);
  double covered = available;
  for (const double r : requests)
    if (r <= 0.0) covered -= r;
  for (std::size_t s = 0; s < requests.size(); ++s) {
    if (requests[s] <= 0.0) continue;
    if (requests[s] <= covered) {
      covered -= requests[s];
    } else {
      fraction[s] = std::max(covered, 0.0) / requests[s];
      covered = 0.0;
    }
  }
  return fraction;
}

// A random sequence of stiffness candidates (scaled up and down as the
// shaping would), displacements and dissipated energies; the check's
// decisions against the direct rule, its budget never negative and the
// injected energy never above the dissipated one.
TEST(HierarchicalPassivityCheck, RandomStiffnessSequence) {
  Random rnd(61u);
  for (const double budget_max : {0.0, 0.05, 1.0}) {
    std::array<Eigen::Matrix3d, kS> K0;
    for (auto& K : K0) {
      K = rnd.spd<3>(10.0, 500.0);
    }
    HierarchicalPassivityCheck<kS> check(kKinds, K0, budget_max);
    double injected = 0.0, dissipated = 0.0, min_budget = 0.0;
    int suspended = 0;
    for (int k = 0; k < 20000; ++k) {
      std::array<Eigen::Matrix3d, kS> cand;
      std::array<Eigen::Vector3d, kS> x;
      for (std::size_t s = 0; s < kS; ++s) {
        // Scale the current stiffness by a factor in [0.8, 1.25] along a
        // random direction (an eq. 3.25-like change), or leave it.
        const Eigen::Vector3d u = rnd.vector(1.0).normalized();
        const double f = rnd.uniform(0.0, 1.0) < 0.3 ? 1.0 : std::exp(rnd.uniform(-0.22, 0.22));
        const Eigen::Matrix3d G = Eigen::Matrix3d::Identity() + (std::sqrt(f) - 1.0) * u * u.transpose();
        cand[s] = G * check.stiffness(s) * G;
        x[s] = rnd.vector(s % 2 == 0 ? 0.1 : 0.3);
      }
      const double D = rnd.uniform(0.0, 1.0) < 0.5 ? 0.0 : rnd.uniform(0.0, 0.02);
      const double available = check.budget() + D;
      std::vector<double> requests(kS);
      for (std::size_t s = 0; s < kS; ++s) {
        requests[s] = (s % 2 == 0 ? 0.5 : 2.0) * x[s].dot((cand[s] - check.stiffness(s)) * x[s]);
      }
      const std::vector<double> expected = direct_fractions(requests, available);
      std::array<Eigen::Matrix3d, kS> before;
      for (std::size_t s = 0; s < kS; ++s) {
        before[s] = check.stiffness(s);
      }
      const PassivityCheckStep<kS> step = check.step(cand, x, D);
      for (std::size_t s = 0; s < kS; ++s) {
        // Sums in another order: a fraction may differ by rounding over the
        // request (measured below 1e-12).
        EXPECT_NEAR(step.fraction[s], expected[s], 1e-9) << "cycle " << k << " subsystem " << s;
        EXPECT_NEAR(step.requested[s], requests[s], 1e-12 * (1.0 + std::abs(requests[s])));
        const Eigen::Matrix3d K_expected =
            before[s] + step.fraction[s] * (0.5 * (cand[s] + cand[s].transpose()) - before[s]);
        EXPECT_LE((check.stiffness(s) - K_expected).norm(), 1e-12 * K_expected.norm());
      }
      injected += step.injected;
      dissipated += D;
      min_budget = std::min(min_budget, step.budget);
      EXPECT_LE(step.budget, budget_max);
      if (step.flags.has(Flag::kSuspended)) {
        ++suspended;
      }
      // The energy bound: what the shaping injected is covered by what the
      // dampers dissipated (the budget starts at 0).
      ASSERT_LE(injected, dissipated + 1e-12 * (1.0 + dissipated));
    }
    EXPECT_GE(min_budget, 0.0);
    EXPECT_GT(suspended, 100);
  }
}

// The lowest priority gives way first: two equal increases, energy for one
// and a half; the rest of the lower one's follows as dissipation allows.
TEST(HierarchicalPassivityCheck, LowestPriorityIsCutBackFirst) {
  const std::array<SpringKind, 2> kinds = {SpringKind::kTranslational, SpringKind::kTranslational};
  const Eigen::Matrix3d K = 100.0 * Eigen::Matrix3d::Identity();
  HierarchicalPassivityCheck<2> check(kinds, {K, K});
  const std::array<Eigen::Matrix3d, 2> up = {2.0 * K, 2.0 * K};
  const std::array<Eigen::Vector3d, 2> x = {Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.1, 0, 0)};
  // Each increase costs 1/2 * 0.01 * 100 = 0.5 J.
  PassivityCheckStep<2> s = check.step(up, x, 0.7);
  EXPECT_EQ(s.fraction[0], 1.0);
  EXPECT_NEAR(s.fraction[1], 0.4, 1e-15);
  EXPECT_TRUE(s.flags.has(Flag::kSuspended));
  EXPECT_LT((check.stiffness(1) - 1.4 * K).norm(), 1e-12);
  EXPECT_NEAR(s.injected, 0.7, 1e-15);
  // Next cycle: task 1 is at 2K already; task 2's remaining 0.3 J of increase
  // is covered by 0.4 J.
  s = check.step(up, x, 0.4);
  EXPECT_EQ(s.fraction[1], 1.0);
  EXPECT_NEAR(s.injected, 0.3, 1e-15);
  EXPECT_LT((check.stiffness(1) - 2.0 * K).norm(), 1e-12);
  // Nothing dissipated: an increase is held entirely.
  s = check.step({2.0 * K, 3.0 * K}, x, 0.0);
  EXPECT_EQ(s.fraction[1], 0.0);
  EXPECT_EQ(check.stiffness(1), 2.0 * K);
  // A decrease of task 1 pays for task 2's increase in the same cycle.
  const std::array<Eigen::Matrix3d, 2> mixed = {K, 3.0 * K};
  s = check.step(mixed, x, 0.0);
  EXPECT_EQ(s.fraction[0], 1.0);
  EXPECT_EQ(s.fraction[1], 1.0);
  EXPECT_NEAR(s.injected, 0.0, 1e-15);
}

TEST(HierarchicalPassivityCheck, NonFiniteInputsKeepTheStiffness) {
  const std::array<SpringKind, 1> kinds = {SpringKind::kRotational};
  const Eigen::Matrix3d K = 10.0 * Eigen::Matrix3d::Identity();
  HierarchicalPassivityCheck<1> check(kinds, {K}, 1.0);
  Eigen::Matrix3d bad = K;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  PassivityCheckStep<1> s = check.step({bad}, {Eigen::Vector3d(0.1, 0.0, 0.0)}, 1.0);
  EXPECT_EQ(s.fraction[0], 0.0);
  EXPECT_TRUE(s.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(check.stiffness(0), K);
  s = check.step({K}, {Eigen::Vector3d(0.1, 0.0, 0.0)}, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(s.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(s.dissipated, 0.0);
  EXPECT_TRUE(std::isfinite(check.budget()));
  s = check.step({K}, {Eigen::Vector3d(0.1, 0.0, 0.0)}, -1.0);
  EXPECT_TRUE(s.flags.has(Flag::kClamped));
  EXPECT_GE(check.budget(), 0.0);
}

// The tank's energy bound over random demands and inflows: the level stays
// in [T_min, T_max] and the energy paid never exceeds T(0) - T_min plus the
// energy dissipated into it, for both admission modes.
TEST(EnergyTank, EnergyBoundOnRandomSequences) {
  Random rnd(62u);
  const EnergyTankParams params{0.05, 0.5, 0.0};
  EnergyTank ramped(0.3, params);
  EnergyTank all_or_nothing(0.3, params);
  double paid_r = 0.0, paid_a = 0.0, in = 0.0, spilled_r = 0.0, spilled_a = 0.0;
  int low = 0, full = 0;
  for (int k = 0; k < 100000; ++k) {
    // Phases of 2000 periods that drain the tank and that fill it.
    const bool draining = (k / 2000) % 2 == 0;
    const double demand = draining ? rnd.uniform(-0.01, 0.03) : rnd.uniform(-0.03, 0.01);
    const double D = rnd.uniform(0.0, 1.0) < 0.3 ? rnd.uniform(0.0, 0.02) : 0.0;
    const TankStep r = ramped.step(demand, D);
    const TankStep a = all_or_nothing.try_pay(demand, D);
    paid_r += r.paid;
    paid_a += a.paid;
    spilled_r += r.spilled;
    spilled_a += a.spilled;
    in += D;
    for (const TankStep* s : {&r, &a}) {
      EXPECT_GE(s->level, params.T_min);
      EXPECT_LE(s->level, params.T_max);
      EXPECT_GE(s->fraction, 0.0);
      EXPECT_LE(s->fraction, 1.0);
    }
    low += r.flags.has(Flag::kTankLow) ? 1 : 0;
    full += r.flags.has(Flag::kTankFull) ? 1 : 0;
    // Rounding: one ulp of ~1 J per step at most.
    const double slack = 1e-15 * (k + 1);
    ASSERT_LE(paid_r, 0.3 - params.T_min + in + slack);
    ASSERT_LE(paid_a, 0.3 - params.T_min + in + slack);
    // The balance closes: T(k) = T(0) + in - paid - spilled.
    ASSERT_NEAR(ramped.level(), 0.3 + in - paid_r - spilled_r, slack);
    ASSERT_NEAR(all_or_nothing.level(), 0.3 + in - paid_a - spilled_a, slack);
  }
  EXPECT_GT(low, 100);
  EXPECT_GT(full, 100);
}

// The ramp: from T_min + ramp down to T_min the admitted fraction falls
// linearly (the ramp of the generated continuous tanks with ramp = T_min),
// and never lets the level below T_min.
TEST(EnergyTank, RampNearTheLowerLimit) {
  const EnergyTankParams params{0.1, 1.0, 0.0};
  for (const double level : {0.25, 0.2, 0.175, 0.15, 0.125, 0.1}) {
    EnergyTank tank(level, params);
    const TankStep s = tank.step(1e-6, 0.0);
    const double expected = std::min(1.0, (level - 0.1) / 0.1);
    EXPECT_NEAR(s.fraction, expected, 1e-12) << level;
  }
  EnergyTank tank(0.12, params);
  const TankStep big = tank.step(1.0, 0.0);  // wants far more than is there
  EXPECT_NEAR(tank.level(), 0.1, 1e-15);
  EXPECT_NEAR(big.paid, 0.02, 1e-15);
  EXPECT_TRUE(big.flags.has(Flag::kTankLow));
}

TEST(EnergyTank, TryPayIsTheGeneratedSampledForm) {
  EnergyTank tank(0.2, EnergyTankParams{0.1, 0.3, 0.0});
  EXPECT_EQ(tank.try_pay(0.15).fraction, 0.0);  // would go below T_min: refused
  EXPECT_EQ(tank.level(), 0.2);
  EXPECT_EQ(tank.try_pay(0.1).fraction, 1.0);  // exactly to T_min: admitted
  EXPECT_NEAR(tank.level(), 0.1, 1e-16);
  const TankStep back = tank.try_pay(-0.5);  // releases: admitted, saturates
  EXPECT_EQ(back.fraction, 1.0);
  EXPECT_NEAR(tank.level(), 0.3, 1e-16);
  EXPECT_NEAR(back.spilled, 0.3, 1e-15);
  EXPECT_TRUE(back.flags.has(Flag::kTankFull));
  EXPECT_NEAR(tank.state(), std::sqrt(0.6), 1e-15);
}

// Increases that want more than the tank holds above T_min get what it
// holds, lowest priority cut first, and the tank ends at T_min: the rounded
// sum of the admitted parts never makes the payment fail and suspend all.
TEST(TankGuardedStiffness, ExhaustingTheTankAdmitsWhatItHolds) {
  std::mt19937_64 rng(20261225u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::array<SpringKind, 2> kinds = {SpringKind::kTranslational, SpringKind::kTranslational};
  const Eigen::Matrix3d K = 100.0 * Eigen::Matrix3d::Identity();
  const std::array<Eigen::Vector3d, 2> x = {Eigen::Vector3d(0.1, 0.0, 0.0), Eigen::Vector3d(0.0, 0.1, 0.0)};
  const EnergyTankParams params{0.01, 1.0, 0.0};
  int exhausted = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double level = 0.01 + 0.05 * u(rng), dissipated = 0.01 * u(rng);
    TankGuardedStiffness<2> guard(kinds, {K, K}, EnergyTank(level, params));
    // Increases of 0.5 J per doubling: together more than the tank holds.
    const std::array<Eigen::Matrix3d, 2> up = {(1.0 + 3.0 * u(rng)) * K, (1.0 + 3.0 * u(rng)) * K};
    const PassivityCheckStep<2> s = guard.step(up, x, dissipated);
    const double available = level - 0.01 + dissipated;
    ASSERT_LE(s.injected, available * (1.0 + 1e-15)) << trial;
    EXPECT_GE(guard.tank().level(), 0.01) << trial;
    if (s.flags.has(Flag::kSuspended)) {
      ++exhausted;
      EXPECT_GT(s.injected, 0.99 * available) << trial;
      EXPECT_GT(s.fraction[0] + s.fraction[1], 0.0) << trial;
    }
  }
  EXPECT_GT(exhausted, 10000);
}

TEST(EnergyTank, NonFiniteInputs) {
  EnergyTank tank(0.2, EnergyTankParams{0.1, 0.3, 0.0});
  TankStep s = tank.step(std::numeric_limits<double>::quiet_NaN(), 0.0);
  EXPECT_EQ(s.fraction, 0.0);
  EXPECT_TRUE(s.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(tank.level(), 0.2);
  s = tank.step(0.01, std::numeric_limits<double>::infinity());
  EXPECT_TRUE(s.flags.has(Flag::kNonFiniteInput));
  EXPECT_NEAR(tank.level(), 0.19, 1e-15);
  // Invalid limits: a tank that pays nothing.
  EnergyTank broken(1.0, EnergyTankParams{-1.0, 0.5, 0.0});
  EXPECT_EQ(broken.step(0.01, 0.0).paid, 0.0);
}

}  // namespace
}  // namespace bondc::control::test
