// step() of every bundled generated controller (generated/controllers) on
// the iiwa, over 1000 states near the experiments' start configurations.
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
#include "ch3_circle_superposition.h"
#include "ch3_line_nullspace.h"
#include "ch3_line_nullspace_decoupled.h"
#include "ch3_line_shaping.h"
#include "ch3_line_superposition.h"
#include "ch4_energy_budget.h"
#include "joint_impedance.h"

namespace {

template <class Controller>
void BM_Step(benchmark::State& st) {
  using Vector = typename Controller::Vector;
  std::mt19937_64 rng(20261214u);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  const Vector q0 = (Vector() << -0.27, 0.7, 0.42, -1.57, 0.0, -1.1, 0.7).finished();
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

BENCHMARK(BM_Step<bondc::controllers::Ch3LineSuperposition>)->Name("Ch3LineSuperposition/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleSuperposition>)->Name("Ch3CircleSuperposition/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3LineNullspace>)->Name("Ch3LineNullspace/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3LineNullspaceDecoupled>)->Name("Ch3LineNullspaceDecoupled/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleNullspace>)->Name("Ch3CircleNullspace/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleNullspaceDecoupled>)->Name("Ch3CircleNullspaceDecoupled/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3LineShaping>)->Name("Ch3LineShaping/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleShaping>)->Name("Ch3CircleShaping/step");
BENCHMARK(BM_Step<bondc::controllers::Ch3CircleShapingTank>)->Name("Ch3CircleShapingTank/step");
BENCHMARK(BM_Step<bondc::controllers::Ch4EnergyBudget>)->Name("Ch4EnergyBudget/step");
BENCHMARK(BM_Step<bondc::controllers::JointImpedance>)->Name("JointImpedance/step");

}  // namespace

BENCHMARK_MAIN();
