#!/usr/bin/env bash
# Builds bondc and runs every test:
#   1. the GoogleTest suites through CTest (g++, -O2 without debug info,
#      build/), but rtcheck's corpus, which step 2 runs;
#   2. the same suites but the numeric ones (the kernels', dexterity's,
#      validation's cross-checks and allocation counts, the full-length
#      experiment tables; see BONDC_NUMERIC_UNIT_TESTS in CMakeLists.txt,
#      and the passivity witnesses) and rtcheck on the generated headers
#      (below), with rtcheck's corpus, under AddressSanitizer
#      + UBSan with clang++-14 (build-asan/, -O1 as the sanitizers'
#      documentation advises, test drivers at -O0, with line tables only:
#      enough for their stack traces), which also builds the libFuzzer
#      targets;
#   3. the parser and pipeline fuzzers side by side, FUZZ_SECONDS
#      (default 30) each, on a seed corpus of every bundled model and the
#      diagnostics and passivity tests; any crash fails.
# Debug information is most of the build time of the Eigen-heavy files
# (docs/benchmarks.md, "Build time"), and a test run does not need it.
# BONDC_QUICK=1 runs step 1 only, all of its tests (for a fast edit-test
# loop).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/setup.sh"
jobs=$(nproc 2>/dev/null || echo 2)

step() { printf '\n== %s\n' "$*"; }

step "build (g++, -O2)"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" >/dev/null
cmake --build build -j "$jobs"
step "tests"
if [ "${BONDC_QUICK:-0}" = 1 ]; then
  ctest --test-dir build --output-on-failure -j "$jobs"
  exit 0
fi
# But rtcheck's corpus (its golden reports), which step 2 runs with the
# tool under the sanitizers: the reports are the same.
ctest --test-dir build --output-on-failure -j "$jobs" -E '^Corpus/RtcheckCorpus\.'

# Sanitizer settings for everything that runs an instrumented binary from
# here on: the build itself (gtest lists each test binary's tests after
# linking it), ctest and the fuzzer. CLN's static allocation is suppressed.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions="$root/scripts/lsan.supp":print_suppressions=0

step "build (clang++-14, ASan + UBSan, fuzzer)"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DBONDC_FUZZ=ON -DBONDC_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j "$jobs"
step "tests under ASan + UBSan"
# Except rtcheck on the generated headers (the longest tests, about 140 s
# each here): a static analysis of committed files, which step 1 runs with
# the same tool; the tool itself runs under the sanitizers on its corpus.
# Neither the install test nor the numeric tests (the full-length
# experiment tables among them) are registered in this build (see
# BONDC_NUMERIC_UNIT_TESTS in CMakeLists.txt): step 1 runs them.
# And the property test of the passivity pass on one shard of its four (2500
# random graphs): the memory it touches is the same in every shard, and
# step 1 runs all 10^4. And the runtime witnesses of the passive verdicts
# (energy balances of simulated models, numbers that step 1 checks; the
# simulator runs under the sanitizers in bondc simulate's own tests).
ctest --test-dir build-asan --output-on-failure -j "$jobs" \
  -E '^rtcheck_generated_|^Shards/PassivityProperty\..*/[123]$|PassiveModelWitness\.'

# The fuzzers run side by side for FUZZ_SECONDS each (a core each): the
# parser fuzzer on raw bytes, the pipeline fuzzer on the models its bytes
# choose. The seed corpus is every bundled model (controllers and robots
# too) and the diagnostics and passivity tests.
seconds=${FUZZ_SECONDS:-30}
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
find models/bondgraphs tests/diagnostics tests/passivity -name '*.bg' -exec cp {} "$corpus"/ \;
# libFuzzer writes the inputs it finds to the first directory; crashes go
# to build-asan/fuzz-artifacts/ and fail this step.
mkdir -p build-asan/fuzz-artifacts
step "parser and pipeline fuzzers, ${seconds} s each"
fuzz() {
  mkdir -p "$corpus/$1"
  ASAN_OPTIONS=detect_leaks=1 build-asan/tests/fuzz/bondc_$1_fuzzer "$corpus/$1" "$corpus" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix=build-asan/fuzz-artifacts/ -print_final_stats=1 2>build-asan/fuzz-$1.log
}
fuzz parser & parser=$!
fuzz pipeline & pipeline=$!
failed=0
for fuzzer in parser pipeline; do
  if wait "${!fuzzer}"; then
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" build-asan/fuzz-$fuzzer.log || true
    echo "$fuzzer fuzzer: no crash in ${seconds} s"
  else
    tail -50 build-asan/fuzz-$fuzzer.log
    echo "the $fuzzer fuzzer found a failure; the input is in build-asan/fuzz-artifacts/" >&2
    failed=1
  fi
done
exit "$failed"
