// Soundness of the passivity verdict on random graphs whose passivity is
// known by construction (property/random_graph.h), through the same stages
// as `bondc passivity`: a graph with a planted active piece must never be
// `passive` or `passive-with-guard`. How often a passive-by-construction
// graph is `not-proved` (the prover's incompleteness) is printed, not
// asserted: docs/benchmarks.md records it.

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "property/random_graph.h"
#include "test_support.h"

namespace bondc::testing {
namespace {

/// Graphs analysed (seeds 0, 1, ... until this many reached the verdict),
/// in shards of every kShards-th seed: separate tests that ctest runs on
/// separate cores, so the longest test of a sanitizer run is a quarter.
constexpr int kGraphs = 10000;
constexpr int kShards = 4;

std::string first_obstacle(const passivity::Report& r) {
  for (const Diagnostic& d : r.findings)
    if (d.severity == Severity::Warning) return d.code;
  return "none";
}

class PassivityProperty : public ::testing::TestWithParam<int> {};

TEST_P(PassivityProperty, NoPlantedActivePieceIsProvedPassive) {
  int analysed = 0, rejected = 0, passive_graphs = 0, not_proved = 0, planted = 0;
  std::map<std::string, int> rejections, incompleteness, caught;
  for (auto seed = static_cast<std::uint64_t>(GetParam()); analysed < kGraphs / kShards; seed += kShards) {
    RandomGraph g = random_graph(seed);
    auto c = compile(g.text, Stage::kPassivity, "random.bg");
    if (!c->ok() || !c->passivity) {
      ++rejected;
      ++rejections[codes(*c).empty() ? "no verdict" : codes(*c).front()];
      ASSERT_LT(rejected, kGraphs / kShards / 10) << "the generator writes graphs the compiler rejects, e.g. seed " << seed
                                       << ":\n" << g.text << rendered(*c);
      continue;
    }
    ++analysed;
    const passivity::Report& r = *c->passivity;
    bool proved = r.verdict != passivity::Verdict::kNotProved;
    if (g.planted == Planted::kNone) {
      ++passive_graphs;
      if (!proved) {
        ++not_proved;
        ++incompleteness[first_obstacle(r)];
      }
      continue;
    }
    ++planted;
    if (!proved) {
      ++caught[first_obstacle(r)];
      continue;
    }
    ADD_FAILURE() << "seed " << seed << ": planted " << planted_name(g.planted) << " (" << disguise_name(g.disguise)
                  << ") proved passive:\n"
                  << g.text;
  }
  std::printf("random graphs: %d analysed (%d rejected by earlier stages), %d with a planted active piece, %d "
              "passive by construction\n",
              analysed, rejected, planted, passive_graphs);
  std::printf("completeness: %d of %d passive graphs not-proved (%.2f %%)\n", not_proved, passive_graphs,
              passive_graphs ? 100.0 * not_proved / passive_graphs : 0.0);
  for (const auto& [code, n] : incompleteness) std::printf("  not-proved by %s: %d\n", code.c_str(), n);
  for (const auto& [code, n] : caught) std::printf("  planted, caught as %s: %d\n", code.c_str(), n);
  for (const auto& [code, n] : rejections) std::printf("  rejected with %s: %d\n", code.c_str(), n);
}

INSTANTIATE_TEST_SUITE_P(Shards, PassivityProperty, ::testing::Range(0, kShards));

}  // namespace
}  // namespace bondc::testing
