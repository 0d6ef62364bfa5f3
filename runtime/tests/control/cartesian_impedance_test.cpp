// Cartesian impedance on SE(3): the energy against a direct evaluation of
// eq. (3.8) through Eigen's quaternion, the wrench against the printed
// formulas D.7/D.14 evaluated with dynamic-size matrices, and the wrench
// against minus the gradient of the energy along body twists (finite
// differences on SE(3)).

#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/cartesian_impedance.h"
#include "bondc/spatial/exp_log.h"
#include "measured.h"
#include "random_inputs.h"

namespace bondc::control::test {
namespace {

// U by the definitions only: dp = b_R_0 (0_p_b - 0_p_e) (D.2), eps the vector
// part of Eigen's quaternion of b_R_e (its sign does not matter in U).
double direct_energy(const spatial::SE3& H, const spatial::SE3& He, const Eigen::MatrixXd& Kp,
                     const Eigen::MatrixXd& Ke) {
  const Eigen::VectorXd dp = H.R.transpose() * (H.p - He.p);
  const Eigen::Quaterniond q(Eigen::Matrix3d(H.R.transpose() * He.R));
  const Eigen::VectorXd eps = q.vec();
  return 0.5 * dp.dot(Kp * dp) + 2.0 * eps.dot(Ke * eps);
}

// D.7 and D.14 as printed, with E = eta I - skew(eps) (D.11), in 6-vectors.
Eigen::VectorXd direct_wrench(const spatial::SE3& H, const spatial::SE3& He, const Eigen::MatrixXd& Kp,
                              const Eigen::MatrixXd& Ke) {
  const Eigen::Vector3d dp = H.R.transpose() * (H.p - He.p);
  Eigen::Quaterniond q(Eigen::Matrix3d(H.R.transpose() * He.R));
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  const Eigen::Vector3d eps = q.vec();
  Eigen::MatrixXd E = q.w() * Eigen::MatrixXd::Identity(3, 3) - spatial::skew(eps);
  Eigen::VectorXd F(6);
  F.head(3) = -Kp * dp;
  F.tail(3) = spatial::skew(dp) * Kp * dp + 2.0 * E.transpose() * Ke * eps;
  return F;
}

// The five-point central difference of f at 0 with step h.
template <class F>
double five_point(F&& f, double h) {
  return (-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h);
}

struct Case {
  spatial::SE3 H, He;
  Eigen::Matrix3d Kp, Ke;
};

Case random_case(Random& rnd) {
  Case c;
  c.H = rnd.pose(1.0);
  c.He = rnd.pose(1.0);
  c.Kp = rnd.spd<3>(50.0, 2000.0);
  c.Ke = rnd.spd<3>(5.0, 200.0);
  return c;
}

// The energy the finite differences differentiate: the direct evaluation,
// not the kernel's own value.
double energy_at(const Case& c, const spatial::SE3& H) { return direct_energy(H, c.He, c.Kp, c.Ke); }

TEST(CartesianImpedance, EnergyMatchesDirectEvaluation) {
  Random rnd(11u);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const Case c = random_case(rnd);
    const double direct = direct_energy(c.H, c.He, c.Kp, c.Ke);
    const double got = cartesian_impedance(c.H, c.He, c.Kp, c.Ke).energy();
    worst = std::max(worst, std::abs(got - direct) / (1.0 + std::abs(direct)));
  }
  // A handful of operations on O(1e3) values: rounding is ~1e-16 relative.
  EXPECT_LT(worst, 1e-13);
  record("worst_relative_energy_error", worst);
}

TEST(CartesianImpedance, WrenchMatchesPrintedFormulas) {
  Random rnd(12u);
  double worst = 0.0;
  for (int trial = 0; trial < 500; ++trial) {
    const Case c = random_case(rnd);
    const Eigen::VectorXd direct = direct_wrench(c.H, c.He, c.Kp, c.Ke);
    const Eigen::VectorXd got = cartesian_impedance(c.H, c.He, c.Kp, c.Ke).wrench.vector();
    worst = std::max(worst, (got - direct).norm() / (1.0 + direct.norm()));
  }
  EXPECT_LT(worst, 1e-13);
  record("worst_relative_wrench_error", worst);
}

// -dU/dxi_k by the five-point stencil along H exp(h e_k) (a body twist):
// truncation h^4 |U^(5)| / 30 and rounding ~ eps |U| / h. With h = 1e-3 and
// |U| and its derivatives below ~1e4 (stiffnesses up to 2000, offsets up to
// 2 m), truncation is below ~3e-10 and rounding below ~2e-9 absolute, and
// |F| is of the same order as the derivatives: 1e-9 relative to |F| + 1
// holds with margin (measured: ~2e-12).
TEST(CartesianImpedance, WrenchIsMinusTheGradientAlongBodyTwists) {
  Random rnd(13u);
  const double h = 1e-3;
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Case c = random_case(rnd);
    const CartesianImpedance imp = cartesian_impedance(c.H, c.He, c.Kp, c.Ke);
    const spatial::Vector6 F = imp.wrench.vector();
    for (int k = 0; k < 6; ++k) {
      auto U = [&](double s) {
        spatial::Vector6 xi = spatial::Vector6::Zero();
        xi[k] = s;
        return energy_at(c, c.H * spatial::exp_se3(spatial::Twist::from_vector(xi)));
      };
      const double dU = five_point(U, h);
      worst = std::max(worst, std::abs(F[k] + dU) / (1.0 + F.norm()));
    }
  }
  EXPECT_LT(worst, 1e-9);
  record("worst_relative_gradient_error", worst);
}

// Near theta = pi the quaternion's scalar part changes sign; U and F do not
// care which of Q, -Q is used, so the gradient holds on both sides.
TEST(CartesianImpedance, GradientHoldsNearHalfTurn) {
  Random rnd(14u);
  const double h = 1e-4;
  for (int trial = 0; trial < 50; ++trial) {
    Case c = random_case(rnd);
    const Eigen::Vector3d axis = rnd.vector(1.0).normalized();
    const double theta = M_PI - rnd.uniform(-1e-3, 1e-3);
    c.He = spatial::SE3{c.H.R * Eigen::AngleAxisd(theta, axis).toRotationMatrix(), c.He.p};
    const spatial::Vector6 F = cartesian_impedance(c.H, c.He, c.Kp, c.Ke).wrench.vector();
    for (int k = 3; k < 6; ++k) {
      auto U = [&](double s) {
        spatial::Vector6 xi = spatial::Vector6::Zero();
        xi[k] = s;
        return energy_at(c, c.H * spatial::exp_se3(spatial::Twist::from_vector(xi)));
      };
      const double dU = five_point(U, h);
      EXPECT_NEAR(F[k], -dU, 1e-6 * (1.0 + F.norm()));
    }
  }
}

TEST(CartesianImpedance, EquilibriumHasZeroWrenchAndEnergy) {
  Random rnd(15u);
  const spatial::SE3 H = rnd.pose(1.0);
  const CartesianImpedance imp = cartesian_impedance(H, H, rnd.spd<3>(10, 100), rnd.spd<3>(1, 10));
  EXPECT_LT(imp.wrench.vector().norm(), 1e-12);
  EXPECT_LT(imp.energy(), 1e-24);
  EXPECT_TRUE(imp.flags.none());
}

// Power balance: F . xi_b = -dU/dt for a body moving with twist xi_b (D.6,
// D.13), here with a random twist rather than a basis twist.
TEST(CartesianImpedance, PowerIsMinusEnergyRate) {
  Random rnd(16u);
  const double h = 1e-4;
  for (int trial = 0; trial < 100; ++trial) {
    const Case c = random_case(rnd);
    const spatial::Twist xi = spatial::Twist::from_vector(rnd.matrix<6, 1>(1.0));
    auto U = [&](double s) {
      return energy_at(c, c.H * spatial::exp_se3(spatial::Twist::from_vector(s * xi.vector())));
    };
    const double rate = five_point(U, h);
    const spatial::Wrench F = cartesian_impedance(c.H, c.He, c.Kp, c.Ke).wrench;
    EXPECT_NEAR(F.power(xi), -rate, 1e-6 * (1.0 + F.vector().norm()));
  }
}

TEST(CartesianImpedance, NonFiniteInputGivesZeroWrenchAndFlag) {
  Random rnd(17u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  spatial::SE3 H = rnd.pose(1.0);
  const spatial::SE3 He = rnd.pose(1.0);
  Eigen::Matrix3d K = rnd.spd<3>(10, 100);
  H.p.x() = nan;
  CartesianImpedance imp = cartesian_impedance(H, He, K, K);
  EXPECT_TRUE(imp.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(imp.wrench.vector(), spatial::Vector6::Zero());
  EXPECT_EQ(imp.energy(), 0.0);
  H.p.x() = 0.0;
  K(1, 2) = inf;
  imp = cartesian_impedance(H, He, Eigen::Matrix3d::Identity(), K);
  EXPECT_TRUE(imp.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(imp.wrench.vector(), spatial::Vector6::Zero());
}

}  // namespace
}  // namespace bondc::control::test
