// Wall time and real-time factor of each experiment of issue 6 (the full
// runs of bondc-experiment, simulation only: no files, no plots), on the
// scenario files of <bin>/../share/bondc/models/scenarios.

#include <string>

#include <benchmark/benchmark.h>

#include "bondc/experiments/experiments.h"

namespace {

void run(benchmark::State& state, const std::string& name) {
  bondc::experiments::ExperimentOptions options;
  options.plots = false;
  double simulated = 0.0;
  double wall = 0.0;
  for (auto _ : state) {
    const bondc::experiments::ExperimentResult r = bondc::experiments::run_experiment(name, options);
    if (!r.error.empty()) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    simulated += r.duration;
    for (const auto& run : r.runs) {
      wall += run.wall_seconds;
    }
    benchmark::DoNotOptimize(r.runs.data());
  }
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = simulated / wall;
}

void BM_Ch3Line(benchmark::State& state) { run(state, "ch3-line"); }
void BM_Ch3Circle(benchmark::State& state) { run(state, "ch3-circle"); }
void BM_Ch4Collision(benchmark::State& state) { run(state, "ch4-collision"); }

BENCHMARK(BM_Ch3Line)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Ch3Circle)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();
BENCHMARK(BM_Ch4Collision)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
