// step() of every bundled generated controller (generated/controllers), over
// 1000 states near its robot's start configuration (the experiments' on the
// iiwa, the models' q0 on the Panda).
// Besides Google Benchmark's mean, each run reports the median and the 99th
// percentile of single calls (steady_clock around each call; its own cost,
// about 20 ns, is included).
// Run: build/bench/controllers/bench_controllers --benchmark_repetitions=5

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "ch3_circle_nullspace.h"
#include "ch3_circle_nullspace_decoupled.h"
#include "ch3_circle_shaping.h"
#include "ch3_circle_shaping_tank.h"
#include "ch3_circle_shaping_unchecked.h"
#include "ch3_circle_superposition.h"
#include "ch3_line_nullspace.h"
#include "ch3_line_nullspace_decoupled.h"
#include "ch3_line_shaping.h"
#include "ch3_line_superposition.h"
#include "ch4_classical.h"
#include "ch4_energy_budget.h"
#include "joint_impedance.h"
#include "joint_impedance_limited.h"
#include "panda_cartesian_impedance.h"
#include "panda_energy_budget.h"
#include "panda_nullspace.h"

namespace {

// The start configurations, rad.
constexpr double kIiwaStart[] = {-0.27, 0.7, 0.42, -1.57, 0.0, -1.1, 0.7};
constexpr double kPandaStart[] = {0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398};

template <class Controller, const double* kStart>
void BM_Step(benchmark::State& st) {
  using Vector = typename Controller::Vector;
  std::mt19937_64 rng(20261214u);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const Vector q0 = Eigen::Map<const Vector>(kStart);
  std::vector<Vector> q(1000), qd(1000);
  for (std::size_t k = 0; k < q.size(); ++k)
    for (int i = 0; i < Controller::kDof; ++i) {
      q[k][i] = q0[i] + u(rng);
      qd[k][i] = u(rng);
    }
  Controller c;
  typename Controller::Telemetry tm;
  Vector tau;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t k = 0;
  double t = 0.0;
  for (auto _ : st) {
    const auto begin = std::chrono::steady_clock::now();
    c.step(t, q[k], qd[k], tau, &tm);
    const auto end = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(tau.data());
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(end - begin).count());
    k = k + 1 == q.size() ? 0 : k + 1;
    t += 0.005;
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    st.counters["median_us"] = ns[ns.size() / 2] * 1e-3;
    st.counters["p99_us"] = ns[ns.size() * 99 / 100] * 1e-3;
  }
}

BENCHMARK(BM_Step<bondc::controllers::Ch3LineSuperposition, kIiwaStart>)->Name("Ch3LineSuperposition/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleSuperposition, kIiwaStart>)->Name("Ch3CircleSuperposition/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3LineNullspace, kIiwaStart>)->Name("Ch3LineNullspace/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3LineNullspaceDecoupled, kIiwaStart>)->Name("Ch3LineNullspaceDecoupled/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleNullspace, kIiwaStart>)->Name("Ch3CircleNullspace/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleNullspaceDecoupled, kIiwaStart>)->Name("Ch3CircleNullspaceDecoupled/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3LineShaping, kIiwaStart>)->Name("Ch3LineShaping/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleShaping, kIiwaStart>)->Name("Ch3CircleShaping/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleShapingTank, kIiwaStart>)->Name("Ch3CircleShapingTank/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleShapingUnchecked, kIiwaStart>)->Name("Ch3CircleShapingUnchecked/step");
BENCHMARK(BM_Step<bondc::controllers::Ch4Classical, kIiwaStart>)->Name("Ch4Classical/step");
BENCHMARK(BM_Step<bondc::controllers::Ch4EnergyBudget, kIiwaStart>)->Name("Ch4EnergyBudget/step");
BENCHMARK(BM_Step<bondc::controllers::JointImpedance, kIiwaStart>)->Name("JointImpedance/step");
BENCHMARK(BM_Step<bondc::controllers::JointImpedanceLimited, kIiwaStart>)->Name("JointImpedanceLimited/step");
BENCHMARK(BM_Step<bondc::controllers::PandaCartesianImpedance, kPandaStart>)->Name("PandaCartesianImpedance/step");
BENCHMARK(BM_Step<bondc::controllers::PandaNullspace, kPandaStart>)->Name("PandaNullspace/step");
BENCHMARK(BM_Step<bondc::controllers::PandaEnergyBudget, kPandaStart>)->Name("PandaEnergyBudget/step");

}  // namespace

BENCHMARK_MAIN();
