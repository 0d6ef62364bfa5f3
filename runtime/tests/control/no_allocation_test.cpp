// Every controller kernel runs without heap allocation: the allocation
// counter (tests/support) counts operator new calls around a cycle that
// uses all of them, on the iiwa, at a regular and at a singular
// configuration, and with NaN inputs (the safe-output paths).

#include <array>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "experiment_cycle.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;

volatile double g_sink = 0.0;

TEST(NoAllocation, ControllerKernels) {
  Random rnd(81u);
  State regular;
  regular.q = rnd.iiwa_configuration();
  regular.qd = rnd.matrix<7, 1>(0.5);
  regular.target_ee = iiwa::pose_iiwa_link_ee(regular.q + rnd.matrix<7, 1>(0.1));
  regular.target_elbow = iiwa_pose(regular.q + rnd.matrix<7, 1>(0.1), 4);
  State singular = regular;
  singular.q = iiwa::Vector::Zero();
  State nan = regular;
  nan.qd[2] = std::numeric_limits<double>::quiet_NaN();
  nan.target_ee.p.x() = std::numeric_limits<double>::infinity();

  HierarchicalPassivityCheck<2> check({SpringKind::kTranslational, SpringKind::kRotational},
                                      {Eigen::Matrix3d(800.0 * Eigen::Matrix3d::Identity()),
                                       Eigen::Matrix3d(60.0 * Eigen::Matrix3d::Identity())},
                                      0.1);
  EnergyTank tank(0.5, EnergyTankParams{0.05, 1.0, 0.0});
  EnergyBudget<7> budget(regular.q);
  double dissipated = 0.0;
  const long before = testing::allocation_count();
  for (int k = 0; k < 10; ++k) {
    for (const State* s : {&regular, &singular, &nan}) {
      const Kinematics kin = kinematics(*s);
      g_sink = g_sink + shaping_torque(*s, kin, check, dissipated).sum() + nullspace_torque(*s, kin).sum() +
               budget_torque(*s, kin, tank, budget).sum();
    }
  }
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

TEST(NoAllocation, CounterSeesAllocations) {
  const long before = testing::allocation_count();
  auto* p = new double(1.0);
  g_sink = g_sink + *p;
  delete p;
  EXPECT_EQ(testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace bondc::control::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
