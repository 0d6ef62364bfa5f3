// Real-time factor of `bondc run`'s loop: each bundled Panda scenario at
// its full length, simulation only (no files, no plots; the controller is
// compiled once, before timing, or taken from the cache). Run from the
// source root; figures in docs/benchmarks.md.

#include <iostream>
#include <string>

#include <benchmark/benchmark.h>

#include "bondc/closedloop/run_setup.h"

namespace {

void run(benchmark::State& state, const std::string& name) {
  bondc::closedloop::RunOverrides overrides;
  overrides.no_plots = true;
  std::optional<bondc::closedloop::PreparedRun> prepared =
      bondc::closedloop::prepare_run("models/scenarios/" + name + ".toml", overrides, std::cerr);
  if (!prepared) {
    state.SkipWithError("the scenario does not prepare (run from the source root)");
    return;
  }
  double simulated = 0.0;
  long cycles = 0;
  for (auto _ : state) {
    const bondc::closedloop::LoopResult r = bondc::closedloop::execute(*prepared);
    if (!r.error.empty()) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    simulated += prepared->scenario.duration;
    cycles += r.cycles;
    benchmark::DoNotOptimize(r.table.rows.data());
  }
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["us_per_cycle"] =
      benchmark::Counter(static_cast<double>(cycles) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_PandaCartesianImpedance(benchmark::State& state) { run(state, "panda_cartesian_impedance"); }
void BM_PandaNullspace(benchmark::State& state) { run(state, "panda_nullspace"); }
void BM_PandaEnergyBudget(benchmark::State& state) { run(state, "panda_energy_budget"); }

BENCHMARK(BM_PandaCartesianImpedance)->Unit(benchmark::kSecond)->Iterations(5)->UseRealTime();
BENCHMARK(BM_PandaNullspace)->Unit(benchmark::kSecond)->Iterations(5)->UseRealTime();
BENCHMARK(BM_PandaEnergyBudget)->Unit(benchmark::kSecond)->Iterations(5)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
