// step() of every bundled controller allocates nothing: regular and
// near-singular configurations, moving equilibria, NaN inputs.

#include <limits>

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "ch3_circle_nullspace.h"
#include "ch3_circle_nullspace_decoupled.h"
#include "ch3_circle_shaping.h"
#include "ch3_circle_shaping_tank.h"
#include "ch3_circle_shaping_unchecked.h"
#include "ch3_circle_superposition.h"
#include "ch3_line_nullspace.h"
#include "ch3_line_nullspace_decoupled.h"
#include "ch3_line_shaping.h"
#include "ch4_energy_budget.h"
#include "ch3_line_superposition.h"
#include "joint_impedance.h"
#include "joint_impedance_limited.h"

namespace bondc {
namespace {

template <class Controller>
long allocations_in_step() {
  using Vector = typename Controller::Vector;
  Controller c;
  typename Controller::Telemetry tm;
  Vector tau;
  const Vector q = (Vector() << -0.27, 0.6, 0.4, -1.5, 0.1, -1.0, 0.6).finished();
  const Vector singular = Vector::Zero();  // the arm stretched upright
  Vector bad = q;
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  const long before = testing::allocation_count();
  for (int k = 0; k < 100; ++k) {
    const double t = 0.005 * k;
    c.step(t, q, Vector::Constant(0.1), tau, &tm);
    c.step(t, singular, Vector::Constant(0.1), tau, &tm);
    c.step(t, bad, Vector::Zero(), tau, &tm);
    c.step(t, q, bad, tau, nullptr);
  }
  return testing::allocation_count() - before;
}

TEST(ControllersDoNotAllocate, LineSuperposition) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3LineSuperposition>(), 0);
}

TEST(ControllersDoNotAllocate, CircleSuperposition) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3CircleSuperposition>(), 0);
}

TEST(ControllersDoNotAllocate, LineNullspace) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3LineNullspace>(), 0);
}

TEST(ControllersDoNotAllocate, LineNullspaceDecoupled) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3LineNullspaceDecoupled>(), 0);
}

TEST(ControllersDoNotAllocate, CircleNullspace) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3CircleNullspace>(), 0);
}

TEST(ControllersDoNotAllocate, CircleNullspaceDecoupled) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3CircleNullspaceDecoupled>(), 0);
}

TEST(ControllersDoNotAllocate, LineShaping) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3LineShaping>(), 0);
}

TEST(ControllersDoNotAllocate, CircleShaping) {
  EXPECT_EQ(allocations_in_step<controllers::Ch3CircleShaping>(), 0);
  EXPECT_EQ(allocations_in_step<controllers::Ch3CircleShapingUnchecked>(), 0);
  EXPECT_EQ(allocations_in_step<controllers::Ch3CircleShapingTank>(), 0);
}

TEST(ControllersDoNotAllocate, EnergyBudget) {
  EXPECT_EQ(allocations_in_step<controllers::Ch4EnergyBudget>(), 0);
}

TEST(ControllersDoNotAllocate, JointImpedance) {
  EXPECT_EQ(allocations_in_step<controllers::JointImpedance>(), 0);
  EXPECT_EQ(allocations_in_step<controllers::JointImpedanceLimited>(), 0);
}

}  // namespace
}  // namespace bondc

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
