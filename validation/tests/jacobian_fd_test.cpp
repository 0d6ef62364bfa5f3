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
