// Wall time of one bondc-rtcheck run over all generated code, as CI's
// rtcheck_generated test runs it (tests/rtcheck/check_generated.cmake: the
// files found now, the same entry points). A child process does the work, so
// only real time means something.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

namespace {

void BM_RtcheckGeneratedCode(benchmark::State& state) {
  const std::string command = std::string("cd '") + BONDC_SOURCE_DIR + "' && '" + BONDC_CMAKE +
                              "' -DRTCHECK='" + BONDC_RTCHECK_EXE +
                              "' -P tests/rtcheck/check_generated.cmake > /dev/null 2>&1";
  for (auto _ : state) {
    if (std::system(command.c_str()) != 0) {
      state.SkipWithError("rtcheck_generated failed: run the test for details");
      break;
    }
  }
}
BENCHMARK(BM_RtcheckGeneratedCode)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
