// The generated robot code and the runtime's real-time parts never allocate:
// the allocation counter (tests/support) counts operator new calls around them.

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "bondc/control/joint_pd_gravity.h"
#include "bondc/spatial.h"
#include "robots.h"

namespace bondc::test {
namespace {

// Results are summed into a volatile so the calls cannot be optimised away.
volatile double g_sink = 0.0;

template <class Robot>
void exercise(const typename Robot::Vector& q, const typename Robot::Vector& qd) {
  double s = 0.0;
  s += Robot::M(q).sum() + Robot::g(q).sum() + Robot::c(q, qd).sum() + Robot::id(q, qd, qd).sum();
  s += Robot::Jb(q).sum() + Robot::Jh(q).sum() + Robot::pose(q).p.sum();
  s += Robot::U(q) + Robot::dT(q, qd).sum() + Robot::links(q).back().p.sum();
  g_sink = g_sink + s;
}

TEST(NoAllocation, GeneratedRobotCode) {
  Sampler<Iiwa14> iiwa(1u);
  Sampler<Planar3R> planar3(2u);
  Sampler<Planar2Link> planar2(3u);
  const auto q1 = iiwa.configuration();
  const auto v1 = iiwa.symmetric(1.0);
  const auto q2 = planar3.configuration();
  const auto v2 = planar3.symmetric(1.0);
  const auto q3 = planar2.configuration();
  const auto v3 = planar2.symmetric(1.0);
  const long before = testing::allocation_count();
  exercise<Iiwa14>(q1, v1);
  exercise<Planar3R>(q2, v2);
  exercise<Planar2Link>(q3, v3);
  const auto poses = bondc::robots::iiwa14::link_poses(q1);
  g_sink = g_sink + poses.back().p.sum();
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

TEST(NoAllocation, SpatialAlgebraAndController) {
  spatial::Twist xi{Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(0.4, 0.5, -0.6)};
  const long before = testing::allocation_count();
  const spatial::SE3 H = spatial::exp_se3(xi);
  const spatial::Twist back = spatial::log_se3(H);
  const spatial::Matrix6 ad = spatial::adjoint(H) * spatial::adjoint_inverse(H);
  const spatial::UnitQuaternion quat = spatial::quaternion_from_rotation(H.R);
  const spatial::Wrench w = spatial::adjoint_transpose_apply(H, spatial::Wrench{xi.v, xi.w});
  const spatial::Twist moved = spatial::adjoint_apply(H, back);
  namespace iiwa = bondc::robots::iiwa14;
  control::JointPdGravity<iiwa::kDof> pd(&iiwa::gravity_torques, iiwa::Vector::Constant(100.0),
                                         iiwa::Vector::Constant(10.0), iiwa::Vector::Zero());
  iiwa::Vector tau;
  pd.step(0.0, iiwa::Vector::Constant(0.1), iiwa::Vector::Zero(), tau);
  g_sink = g_sink + back.v.sum() + ad.sum() + quat.w + w.f.sum() + moved.w.sum() + tau.sum() +
           spatial::log_so3(spatial::exp_so3(xi.w)).sum() + spatial::unskew(spatial::skew(xi.v)).sum();
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

// The counter works: a heap allocation is seen.
TEST(NoAllocation, CounterSeesAllocations) {
  const long before = testing::allocation_count();
  auto* p = new double(1.0);
  g_sink = g_sink + *p;
  delete p;
  EXPECT_EQ(testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace bondc::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
