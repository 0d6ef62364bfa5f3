// The numeric forward kinematics, Jacobians and CRBA over a RobotModel against
// the generated headers (symbolic FK/CRBA, checked against Simbody in
// validation/tests), at random configurations within the joint limits.

#include <algorithm>
#include <cstddef>

#include <gtest/gtest.h>

#include "bondc/dexterity/kinematics.h"
#include "bondc/dexterity/mass_matrix.h"
#include "robots.h"
#include "test_robots.h"

namespace bondc::dexterity::test {
namespace {

// The threshold for the numeric algorithms against generated code.
constexpr double kTolerance = 1e-12;
constexpr int kSamples = 300;

template <class Robot>
class NumericAgainstGenerated : public ::testing::Test {};

using Robots = ::testing::Types<bondc::test::Iiwa14, bondc::test::Planar3R, bondc::test::Planar2Link>;
TYPED_TEST_SUITE(NumericAgainstGenerated, Robots);

TYPED_TEST(NumericAgainstGenerated, PoseJacobiansAndMassMatrix) {
  using Robot = TypeParam;
  const robot::RobotModel model = load(Robot::kUrdf);
  ASSERT_EQ(model.dof(), Robot::kDof);
  const robot::Frame* frame = model.find_frame(Robot::kFrame);
  ASSERT_NE(frame, nullptr);
  Data data(model);
  bondc::test::Sampler<Robot> sampler(7u);
  double e_pose = 0, e_Jh = 0, e_Jb = 0, e_M = 0, e_links = 0;
  for (int k = 0; k < kSamples; ++k) {
    const typename Robot::Vector q = sampler.configuration();
    const Eigen::VectorXd qx = q;
    const Eigen::MatrixXd& M = mass_matrix(model, data, qx);
    e_M = std::max(e_M, relative_difference(M, Robot::M(q)));
    e_pose = std::max(e_pose, relative_difference(frame_pose(data, *frame).homogeneous(),
                                                  Robot::pose(q).homogeneous()));
    e_Jh = std::max(e_Jh, relative_difference(
                              frame_jacobian(model, data, *frame, ReferenceFrame::kLocalWorldAligned),
                              Robot::Jh(q)));
    e_Jb = std::max(e_Jb, relative_difference(frame_jacobian(model, data, *frame, ReferenceFrame::kLocal),
                                              Robot::Jb(q)));
    const auto links = Robot::links(q);
    for (std::size_t l = 0; l < links.size(); ++l) {
      const robot::Frame* link = model.find_frame(std::string(Robot::kLinkNames[l]));
      ASSERT_NE(link, nullptr);
      e_links = std::max(e_links, relative_difference(frame_pose(data, *link).homogeneous(),
                                                      links[l].homogeneous()));
    }
  }
  EXPECT_LE(e_M, kTolerance);
  EXPECT_LE(e_pose, kTolerance);
  EXPECT_LE(e_Jh, kTolerance);
  EXPECT_LE(e_Jb, kTolerance);
  EXPECT_LE(e_links, kTolerance);
}

TEST(RobotMass, SumsTheMovingBodies) {
  // Planar 3R of appendix A.2: three links of 1 kg.
  EXPECT_EQ(robot_mass(load("models/robots/planar_3r.urdf")), 3.0);
}

}  // namespace
}  // namespace bondc::dexterity::test
