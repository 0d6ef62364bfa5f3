// J_b(q) qd equals the body twist of the frame obtained by differentiating the
// generated forward kinematics numerically: xi = log(H(q)^-1 H(q + h qd)) / h,
// taken as a central difference (eq. 3.2).

#include <gtest/gtest.h>

#include "bondc/spatial/exp_log.h"
#include "robots.h"

namespace bondc::test {
namespace {

// Acceptance threshold of issue 4.
constexpr double kTolerance = 1e-7;
// Central differences: truncation error ~ h^2 |qd|^3 and rounding ~ eps / h
// balance near h = eps^(1/3) ~ 6e-6, both then ~1e-10.
constexpr double kStep = 6e-6;

template <class Robot>
class BodyJacobian : public ::testing::Test {};

using Robots = ::testing::Types<Iiwa14, Planar3R, Planar2Link>;
TYPED_TEST_SUITE(BodyJacobian, Robots);

TYPED_TEST(BodyJacobian, MatchesFiniteDifferenceBodyTwist) {
  using Robot = TypeParam;
  Sampler<Robot> sampler(42u);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    const typename Robot::Vector qd = sampler.symmetric(1.0);
    const spatial::SE3 H_inv = Robot::pose(q).inverse();
    const spatial::Vector6 forward = spatial::log_se3(H_inv * Robot::pose(q + kStep * qd)).vector();
    const spatial::Vector6 backward = spatial::log_se3(H_inv * Robot::pose(q - kStep * qd)).vector();
    const spatial::Vector6 fd = (forward - backward) / (2.0 * kStep);
    const spatial::Vector6 analytic = Robot::Jb(q) * qd;
    worst = std::max(worst, (fd - analytic).cwiseAbs().maxCoeff());
  }
  std::printf("%s: max |J_b qd - finite-difference twist| = %.2e\n", Robot::kUrdf, worst);
  EXPECT_LE(worst, kTolerance);
}

// g(q) = dU_g/dq (eq. 3.1), against central differences of the generated
// potential energy, relative to the largest gravity torque.
TYPED_TEST(BodyJacobian, GravityIsGradientOfPotentialEnergy) {
  using Robot = TypeParam;
  Sampler<Robot> sampler(44u);
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    typename Robot::Vector fd;
    for (int i = 0; i < Robot::kDof; ++i) {
      typename Robot::Vector dq = Robot::Vector::Zero();
      dq[i] = kStep;
      fd[i] = (Robot::U(q + dq) - Robot::U(q - dq)) / (2.0 * kStep);
    }
    const typename Robot::Vector g = Robot::g(q);
    const double scale = std::max(g.cwiseAbs().maxCoeff(), 1.0);
    worst = std::max(worst, (fd - g).cwiseAbs().maxCoeff() / scale);
  }
  std::printf("%s: max |g - dU/dq (finite differences)| / max(|g|, 1 N m) = %.2e\n", Robot::kUrdf,
              worst);
  EXPECT_LE(worst, kTolerance);
}

// The hybrid Jacobian's rows are the body Jacobian's rows in world axes
// (the velocity of the frame origin and the angular velocity), up to the
// issue's 1e-10 acceptance threshold for derived quantities.
TYPED_TEST(BodyJacobian, HybridJacobianIsBodyJacobianInWorldAxes) {
  using Robot = TypeParam;
  Sampler<Robot> sampler(43u);
  for (int k = 0; k < 100; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    const Eigen::Matrix3d R = Robot::pose(q).R;
    const auto Jb = Robot::Jb(q);
    const auto Jh = Robot::Jh(q);
    EXPECT_LE((R * Jb.template topRows<3>() - Jh.template topRows<3>()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LE((R * Jb.template bottomRows<3>() - Jh.template bottomRows<3>()).cwiseAbs().maxCoeff(),
              1e-10);
  }
}

}  // namespace
}  // namespace bondc::test
