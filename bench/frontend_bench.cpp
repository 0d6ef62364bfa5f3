// Parse + check + causality on generated chains of mass-spring-damper cells
// (10^3, 10^4, 10^5 elements). Issue target: the 10^5 case within 1 s and
// the time growing linearly (the O(N) fit is reported as BigO / RMS).
// Each size runs for at least 3 s, so the figures are steady-state: the
// first run of a process also pays the kernel's first-touch page faults for
// its ~220 MB at 10^5 (measured separately with `time bondc check`, see
// docs/benchmarks.md).

#include <benchmark/benchmark.h>

#include <string>

#include "driver/pipeline.h"

namespace {

// A ladder of cells: 1-junction with a mass and a damper, 0-junction with a
// spring, linked to the next cell: 5 elements per cell plus one source.
std::string chain_model(int elements) {
  const int cells = elements / 5;
  std::string text;
  text.reserve(static_cast<std::size_t>(cells) * 200);
  text += "model Chain {\n  param m: kg = 1;\n  param k: N/m = 100;\n  param b: N*s/m = 0.5;\n  input F: N;\n";
  text += "  Se drive { e = F; }\n  bond drive -> v0;\n";
  for (int i = 0; i < cells; ++i) {
    std::string s = std::to_string(i);
    text += "  1 v" + s + ";\n  I m" + s + " { state p: N*s; H = p^2 / (2*m); }\n  R r" + s +
            " { e = b * f; }\n  0 n" + s + ";\n  C k" + s + " { state x: m; H = 0.5 * k * x^2; }\n";
    text += "  bond v" + s + " -> m" + s + ";\n  bond v" + s + " -> r" + s + ";\n  bond v" + s + " -> n" + s +
            ";\n  bond n" + s + " -> k" + s + ";\n";
    if (i + 1 < cells) text += "  bond n" + s + " -> v" + std::to_string(i + 1) + ";\n";
  }
  text += "}\n";
  return text;
}

void BM_ParseCheckCausality(benchmark::State& state) {
  const int elements = static_cast<int>(state.range(0));
  const std::string text = chain_model(elements);
  for (auto _ : state) {
    bondc::Compilation c(20);
    bool ok = bondc::run_pipeline(c, "chain.bg", {}, text);
    if (!ok || !c.causality) state.SkipWithError("the generated chain did not compile");
    benchmark::DoNotOptimize(c.causality->effort_setter.data());
  }
  state.SetComplexityN(elements);
  state.counters["elements"] = elements;
  state.counters["bytes"] = static_cast<double>(text.size());
}

BENCHMARK(BM_ParseCheckCausality)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->Complexity(benchmark::oN);

}  // namespace

BENCHMARK_MAIN();
