// J_b(q) qd equals the body twist of the frame obtained by differentiating the
// generated forward kinematics numerically: xi = log(H(q)^-1 H(q + h qd)) / h,
// taken as a central difference (eq. 3.2).

#include <gtest/gtest.h>

#include "bondc/spatial/exp_log.h"
#include "robots.h"
#include "robots/mixed_joints.h"

namespace bondc::test {
namespace {

// Acceptance threshold of issue 4.
constexpr double kTolerance = 1e-7;
// Central differences: truncation error ~ h^2 |qd|^3 and rounding ~ eps / h
// balance near h = eps^(1/3) ~ 6e-6, both then ~1e-10.
constexpr double kStep = 6e-6;

// Generated at build time from validation/tests/data/mixed_joints.urdf.
BONDC_TEST_ROBOT_TRAITS(MixedJoints, bondc::robots::mixed_joints,
                        "validation/tests/data/mixed_joints.urdf", gripper);

template <class Robot>
class BodyJacobian : public ::testing::Test {};

using Robots = ::testing::Types<Iiwa14, Planar3R, Planar2Link, MixedJoints>;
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

// dT/dq at fixed qd against central differences of T = 1/2 qd^T M(q) qd, and
// the Christoffel identity M' qd = C qd + C^T qd (Murray-Li-Sastry lemma 4.2)
// with M' = dM/dt along qd by central differences.
TYPED_TEST(BodyJacobian, KineticEnergyGradient) {
  using Robot = TypeParam;
  Sampler<Robot> sampler(45u);
  double worst_grad = 0.0, worst_identity = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    const typename Robot::Vector qd = sampler.symmetric(2.0);
    const auto T = [&qd](const typename Robot::Vector& at) { return 0.5 * qd.dot(Robot::M(at) * qd); };
    typename Robot::Vector fd;
    for (int i = 0; i < Robot::kDof; ++i) {
      typename Robot::Vector dq = Robot::Vector::Zero();
      dq[i] = kStep;
      fd[i] = (T(q + dq) - T(q - dq)) / (2.0 * kStep);
    }
    const typename Robot::Vector dT = Robot::dT(q, qd);
    const double scale = std::max(dT.cwiseAbs().maxCoeff(), 1.0);
    worst_grad = std::max(worst_grad, (fd - dT).cwiseAbs().maxCoeff() / scale);
    const typename Robot::Vector mdot_qd =
        (Robot::M(q + kStep * qd) - Robot::M(q - kStep * qd)) / (2.0 * kStep) * qd;
    const typename Robot::Vector sum = Robot::c(q, qd) + dT;
    worst_identity = std::max(worst_identity, (mdot_qd - sum).cwiseAbs().maxCoeff() /
                                                  std::max(sum.cwiseAbs().maxCoeff(), 1.0));
  }
  std::printf("%s: dT/dq vs finite differences %.2e, M' qd - (C qd + dT/dq) %.2e\n", Robot::kUrdf,
              worst_grad, worst_identity);
  EXPECT_LE(worst_grad, kTolerance);
  EXPECT_LE(worst_identity, kTolerance);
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
