// Generated kinematics and dynamics against the independent Simbody model of
// the same URDF, at 1000 random configurations within the joint limits.

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "bondc/validation/simbody_plant.h"
#include "robots.h"
#include "robots/mixed_joints.h"

namespace bondc::test {
namespace {

// Acceptance threshold of issue 4: max relative error <= 1e-10.
constexpr double kTolerance = 1e-10;
constexpr int kSamples = 1000;

// Generated at build time from validation/tests/data/mixed_joints.urdf.
BONDC_TEST_ROBOT_TRAITS(MixedJoints, bondc::robots::mixed_joints,
                        "validation/tests/data/mixed_joints.urdf", gripper);

template <class Robot>
class CrossValidation : public ::testing::Test {};

using Robots = ::testing::Types<Iiwa14, Planar3R, Planar2Link, MixedJoints>;
TYPED_TEST_SUITE(CrossValidation, Robots);

TYPED_TEST(CrossValidation, MatchesSimbodyAtRandomConfigurations) {
  using Robot = TypeParam;
  std::string error;
  const auto plant = validation::SimbodyPlant::create(Robot::kUrdf, {}, error);
  ASSERT_NE(plant, nullptr) << error;
  ASSERT_EQ(plant->dof(), Robot::kDof);
  for (int i = 0; i < Robot::kDof; ++i) {
    EXPECT_EQ(plant->joint_names()[static_cast<std::size_t>(i)],
              Robot::kJointNames[static_cast<std::size_t>(i)]);
  }
  const validation::FrameSpec frame{Robot::kFrame, {}};
  Sampler<Robot> sampler(20261214u);
  double e_M = 0, e_g = 0, e_id = 0, e_Jb = 0, e_Jh = 0, e_pose = 0, e_U = 0;
  for (int k = 0; k < kSamples; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    const typename Robot::Vector qd = sampler.symmetric(2.0);
    const typename Robot::Vector qdd = sampler.symmetric(5.0);
    e_M = std::max(e_M, relative_error(Robot::M(q), plant->mass_matrix(q)));
    e_g = std::max(e_g, relative_error(Robot::g(q), plant->gravity_torques(q)));
    e_id = std::max(e_id, relative_error(Robot::id(q, qd, qdd), plant->inverse_dynamics(q, qd, qdd)));
    Eigen::MatrixXd J;
    ASSERT_TRUE(plant->body_jacobian(q, frame, J));
    e_Jb = std::max(e_Jb, relative_error(Robot::Jb(q), J));
    ASSERT_TRUE(plant->hybrid_jacobian(q, frame, J));
    e_Jh = std::max(e_Jh, relative_error(Robot::Jh(q), J));
    spatial::SE3 pose;
    ASSERT_TRUE(plant->frame_pose(q, frame, pose));
    e_pose = std::max(e_pose, relative_error(Robot::pose(q).homogeneous(), pose.homogeneous()));
    // Forward kinematics of every link.
    const auto links = Robot::links(q);
    for (std::size_t l = 0; l < links.size(); ++l) {
      ASSERT_TRUE(plant->frame_pose(q, {std::string(Robot::kLinkNames[l]), {}}, pose));
      e_pose = std::max(e_pose, relative_error(links[l].homogeneous(), pose.homogeneous()));
    }
    const double u_ref = plant->potential_energy(q);
    e_U = std::max(e_U, std::fabs(Robot::U(q) - u_ref) / std::max(std::fabs(u_ref), 1e-300));
  }
  std::printf("%s: max relative error M %.2e g %.2e ID %.2e J_b %.2e J_hybrid %.2e poses %.2e "
              "U_g %.2e\n",
              Robot::kUrdf, e_M, e_g, e_id, e_Jb, e_Jh, e_pose, e_U);
  EXPECT_LE(e_U, kTolerance);
  EXPECT_LE(e_M, kTolerance);
  EXPECT_LE(e_g, kTolerance);
  EXPECT_LE(e_id, kTolerance);
  EXPECT_LE(e_Jb, kTolerance);
  EXPECT_LE(e_Jh, kTolerance);
  EXPECT_LE(e_pose, kTolerance);
}

// The generated pieces are consistent with each other: inverse dynamics is
// M qdd + C qd + g (eq. 3.1).
TYPED_TEST(CrossValidation, InverseDynamicsSplitsIntoMassCoriolisGravity) {
  using Robot = TypeParam;
  Sampler<Robot> sampler(7u);
  for (int k = 0; k < 100; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    const typename Robot::Vector qd = sampler.symmetric(2.0);
    const typename Robot::Vector qdd = sampler.symmetric(5.0);
    const typename Robot::Vector sum = Robot::M(q) * qdd + Robot::c(q, qd) + Robot::g(q);
    EXPECT_LE(relative_error(Robot::id(q, qd, qdd), sum), kTolerance);
  }
}

// A declared frame with a fixed offset (--frame tcp=gripper@x,y,z,r,p,y).
TEST(CrossValidationFrames, DeclaredFrameWithOffset) {
  namespace mj = bondc::robots::mixed_joints;
  std::string error;
  const auto plant = validation::SimbodyPlant::create(MixedJoints::kUrdf, {}, error);
  ASSERT_NE(plant, nullptr) << error;
  validation::FrameSpec tcp{"gripper", {}};
  tcp.link_H_frame.p = Eigen::Vector3d(0.05, 0.0, 0.02);
  tcp.link_H_frame.R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  Sampler<MixedJoints> sampler(99u);
  double worst = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const mj::Vector q = sampler.configuration();
    spatial::SE3 pose;
    Eigen::MatrixXd Jb, Jh;
    ASSERT_TRUE(plant->frame_pose(q, tcp, pose));
    ASSERT_TRUE(plant->body_jacobian(q, tcp, Jb));
    ASSERT_TRUE(plant->hybrid_jacobian(q, tcp, Jh));
    worst = std::max(worst, relative_error(mj::pose_tcp(q).homogeneous(), pose.homogeneous()));
    worst = std::max(worst, relative_error(mj::body_jacobian_tcp(q), Jb));
    worst = std::max(worst, relative_error(mj::hybrid_jacobian_tcp(q), Jh));
  }
  std::printf("tcp frame with offset: max relative error %.2e\n", worst);
  EXPECT_LE(worst, kTolerance);
}

}  // namespace
}  // namespace bondc::test
