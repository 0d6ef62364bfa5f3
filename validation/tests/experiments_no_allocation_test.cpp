// The experiments' real-time pieces never allocate: the trajectories of
// sec. 3.5, the momentum observer and the superposition stand-in's step()
// (the allocation counter of tests/support counts operator new calls).

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "bondc/control/momentum_observer.h"
#include "bondc/control/trajectory_circle.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/iiwa14_model.h"
#include "bondc/experiments/superposition_standin.h"

namespace bondc::test {
namespace {

namespace ex = bondc::experiments;
using Vector = ex::Iiwa14Model::Vector;

volatile double g_sink = 0.0;

TEST(NoAllocation, TrajectoriesObserverAndStandin) {
  Vector q;
  q << 0.3, 0.7, -0.4, -1.2, 0.5, 0.9, -0.2;
  const Vector qd = Vector::Constant(0.1);
  const spatial::SE3 X = ex::Iiwa14Model::flange_pose(q);
  const control::LineTrajectory line = control::LineTrajectory::experiment1(X.p, X.R);
  const control::CircleTrajectory circle = control::CircleTrajectory::experiment2(X.p, X.R);
  control::MomentumObserver<7> observer(100.0, 0.005);
  const auto momentum = [&] { return Vector(ex::Iiwa14RotorModel::mass(q) * qd); };
  const auto beta = [&] { return Vector(ex::Iiwa14Model::coriolis_transpose(q, qd) - ex::Iiwa14Model::gravity(q)); };
  const ex::SuperpositionGains gains{.k_flange = 1500.0, .zeta_flange = 0.6, .k_elbow = 800.0,
                                     .zeta_elbow = 0.6, .k_rotation = 60.0,
                                     .zeta_rotation = 0.6, .beta = 1.2};
  ex::SuperpositionStandin<ex::Iiwa14Model, control::CircleTrajectory> standin(gains, circle, q);
  ex::SuperpositionTelemetry telemetry;
  Vector tau;
  const long before = testing::allocation_count();
  observer.reset(momentum(), beta());
  double s = 0.0;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.37 * k;
    s += line.at(t).p.sum() + circle.at(t).v.sum();
    standin.step(t, q, qd, tau, &telemetry);
    s += tau.sum() + telemetry.l_c + observer.update(momentum(), beta(), tau).sum();
  }
  g_sink = g_sink + s;
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

}  // namespace
}  // namespace bondc::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
