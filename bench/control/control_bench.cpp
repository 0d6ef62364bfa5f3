// The controller kernels one by one, and experiment 2's controllers (three
// tasks on the iiwa, sec. 3.5.2) assembled from them, on 1000 random
// configurations within the joint limits.
// Run: build/bench/control/bench_control --benchmark_repetitions=5

#include <array>
#include <vector>

#include <benchmark/benchmark.h>

#include "experiment_cycle.h"

namespace {

using namespace bondc::control;
using namespace bondc::control::test;
namespace iiwa = bondc::robots::iiwa14;

constexpr int kSamples = 1000;

struct Sample {
  State state;
  Kinematics kin;
  ConsistentTask<7> t2, t3;
};

const std::vector<Sample>& samples() {
  static const std::vector<Sample> s = [] {
    std::vector<Sample> out;
    Random rnd(20261214u);
    for (int k = 0; k < kSamples; ++k) {
      Sample x;
      x.state.q = rnd.iiwa_configuration();
      x.state.qd = rnd.matrix<7, 1>(0.5);
      x.state.target_ee = iiwa::pose_iiwa_link_ee(x.state.q + rnd.matrix<7, 1>(0.1));
      x.state.target_elbow = iiwa_pose(x.state.q + rnd.matrix<7, 1>(0.1), 4);
      x.kin = kinematics(x.state);
      ConsistentTaskHierarchy<7> h(x.kin.M_inv);
      (void)h.add(x.kin.J_ee, TaskRows::kTranslation);
      x.t2 = h.add(x.kin.J_el, TaskRows::kTranslation);
      x.t3 = h.add(x.kin.J_ee, TaskRows::kRotation);
      out.push_back(x);
    }
    return out;
  }();
  return s;
}

template <class F>
void run(benchmark::State& st, F&& f) {
  const auto& s = samples();
  std::size_t i = 0;
  for (auto _ : st) {
    f(s[i]);
    i = i + 1 == s.size() ? 0 : i + 1;
  }
}

void BM_Kinematics(benchmark::State& st) {
  run(st, [](const Sample& x) { benchmark::DoNotOptimize(kinematics(x.state)); });
}
void BM_CartesianImpedance(benchmark::State& st) {
  run(st, [](const Sample& x) {
    benchmark::DoNotOptimize(cartesian_impedance(x.kin.H_ee, x.state.target_ee, exp2::kK1, exp2::kK3));
  });
}
void BM_CartesianDamping(benchmark::State& st) {
  run(st, [](const Sample& x) {
    benchmark::DoNotOptimize(cartesian_damping(x.t3.lambda_inv, exp2::kK1, exp2::kK3));
  });
}
void BM_NullspaceDampingCompletion(benchmark::State& st) {
  run(st, [](const Sample& x) {
    iiwa::Matrix B = iiwa::Matrix::Zero();
    add_task_damping<7>(B, x.kin.J_ee, Eigen::Matrix<double, 6, 6>::Identity());
    benchmark::DoNotOptimize(complete_nullspace_damping<7>(B));
  });
}
void BM_NullspaceProjector(benchmark::State& st) {
  run(st, [](const Sample& x) {
    benchmark::DoNotOptimize(nullspace_projector<7>(x.kin.J_ee, x.kin.M_inv, TaskRows::kTranslation));
  });
}
void BM_ConsistentHierarchyThreeTasks(benchmark::State& st) {
  run(st, [](const Sample& x) {
    ConsistentTaskHierarchy<7> h(x.kin.M_inv);
    benchmark::DoNotOptimize(h.add(x.kin.J_ee, TaskRows::kTranslation));
    benchmark::DoNotOptimize(h.add(x.kin.J_el, TaskRows::kTranslation));
    benchmark::DoNotOptimize(h.add(x.kin.J_ee, TaskRows::kRotation));
  });
}
void BM_ConstrainedTaskMass(benchmark::State& st) {
  run(st, [](const Sample& x) {
    benchmark::DoNotOptimize(constrained_task_mass(x.t2.lambda_c_inv.topLeftCorner<3, 3>(),
                                                   x.t2.lambda_inv.topLeftCorner<3, 3>(), exp2::kK2,
                                                   exp2::kRobotMass));
  });
}
void BM_ConstrainedTaskInertia(benchmark::State& st) {
  run(st, [](const Sample& x) {
    benchmark::DoNotOptimize(constrained_task_inertia(x.t3.lambda_c_inv.bottomRightCorner<3, 3>(),
                                                      x.t3.lambda_inv.bottomRightCorner<3, 3>(), exp2::kK3));
  });
}
void BM_HierarchicalPassivityCheck(benchmark::State& st) {
  HierarchicalPassivityCheck<2> check({SpringKind::kTranslational, SpringKind::kRotational},
                                      {exp2::kK2, exp2::kK3});
  run(st, [&](const Sample& x) {
    benchmark::DoNotOptimize(
        check.step({exp2::kK2 * 0.9, exp2::kK3 * 1.1}, {x.state.qd.head<3>(), x.state.qd.tail<3>()}, 0.01));
  });
}
void BM_EnergyTank(benchmark::State& st) {
  EnergyTank tank(0.5, EnergyTankParams{0.05, 1.0, 0.0});
  run(st, [&](const Sample& x) { benchmark::DoNotOptimize(tank.step(1e-3 * x.state.qd[0], 1e-3)); });
}
void BM_EnergyBudget(benchmark::State& st) {
  EnergyBudget<7> budget(iiwa::Vector::Zero());
  run(st, [&](const Sample& x) {
    const EnergyBudgetStep<7> s = budget.update(0.3 * x.state.qd[1] * x.state.qd[1], 0.0, 0.3, x.state.q, 0.005);
    benchmark::DoNotOptimize(budget.torque(s, x.state.qd, x.state.qd, x.state.q));
  });
}
// Experiment 2's controllers from q, qd to tau, model evaluation included.
void BM_ShapingControllerThreeTasks(benchmark::State& st) {
  HierarchicalPassivityCheck<2> check({SpringKind::kTranslational, SpringKind::kRotational},
                                      {exp2::kK2, exp2::kK3}, 0.1);
  double dissipated = 0.0;
  run(st, [&](const Sample& x) {
    const Kinematics k = kinematics(x.state);
    benchmark::DoNotOptimize(shaping_torque(x.state, k, check, dissipated));
  });
}
void BM_NullspaceControllerThreeTasks(benchmark::State& st) {
  run(st, [](const Sample& x) {
    const Kinematics k = kinematics(x.state);
    benchmark::DoNotOptimize(nullspace_torque(x.state, k));
  });
}
void BM_EnergyBudgetController(benchmark::State& st) {
  EnergyTank tank(0.5, EnergyTankParams{0.05, 1.0, 0.0});
  EnergyBudget<7> budget(iiwa::Vector::Zero());
  run(st, [&](const Sample& x) {
    const Kinematics k = kinematics(x.state);
    benchmark::DoNotOptimize(budget_torque(x.state, k, tank, budget));
  });
}

BENCHMARK(BM_Kinematics);
BENCHMARK(BM_CartesianImpedance);
BENCHMARK(BM_CartesianDamping);
BENCHMARK(BM_NullspaceDampingCompletion);
BENCHMARK(BM_NullspaceProjector);
BENCHMARK(BM_ConsistentHierarchyThreeTasks);
BENCHMARK(BM_ConstrainedTaskMass);
BENCHMARK(BM_ConstrainedTaskInertia);
BENCHMARK(BM_HierarchicalPassivityCheck);
BENCHMARK(BM_EnergyTank);
BENCHMARK(BM_EnergyBudget);
BENCHMARK(BM_ShapingControllerThreeTasks);
BENCHMARK(BM_NullspaceControllerThreeTasks);
BENCHMARK(BM_EnergyBudgetController);

}  // namespace

BENCHMARK_MAIN();
