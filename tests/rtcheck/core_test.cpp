// The analysis core without Clang: entry patterns, suppression comments,
// options, the rules, and where findings of a call graph are reported.

#include <gtest/gtest.h>

#include <sstream>

#include "rtcheck/analysis.h"
#include "rtcheck/entry_pattern.h"
#include "rtcheck/options.h"
#include "rtcheck/report.h"
#include "rtcheck/rules.h"
#include "rtcheck/suppression.h"

namespace bondc::rtcheck {
namespace {

TEST(EntryPattern, MatchesQualifiedNamesAndTheirTails) {
  EXPECT_TRUE(matches_entry("step", "step"));
  EXPECT_TRUE(matches_entry("step", "app::Controller::step"));
  EXPECT_TRUE(matches_entry("Controller::step", "app::Controller::step"));
  EXPECT_FALSE(matches_entry("step", "app::Controller::step_once"));
  EXPECT_FALSE(matches_entry("troller::step", "app::Controller::step"));
  EXPECT_TRUE(matches_entry("bondc::robots::*", "bondc::robots::iiwa14::mass_matrix"));
  EXPECT_FALSE(matches_entry("bondc::robots::*", "bondc::spatial::skew"));
  EXPECT_TRUE(matches_entry("*_jacobian_*", "bondc::robots::iiwa14::body_jacobian_tool"));
  EXPECT_TRUE(matches_entry("*", "anything"));
}

TEST(Suppression, WellFormed) {
  auto c = parse_suppression("// rtcheck: allow(heap, exception) reason: reserved in the constructor");
  ASSERT_TRUE(c && c->suppression);
  EXPECT_EQ(c->suppression->categories, (std::vector<Category>{Category::kHeap, Category::kException}));
  EXPECT_EQ(c->suppression->reason, "reserved in the constructor");
  auto block = parse_suppression("/* rtcheck: allow(virtual) reason: one plug-in per robot */");
  ASSERT_TRUE(block && block->suppression);
  EXPECT_EQ(block->suppression->reason, "one plug-in per robot");
}

TEST(Suppression, MalformedOnesAreErrors) {
  EXPECT_FALSE(parse_suppression("// an ordinary comment that mentions rtcheck: nothing"));
  EXPECT_FALSE(parse_suppression("/// Documentation."));
  auto no_reason = parse_suppression("// rtcheck: allow(heap)");
  ASSERT_TRUE(no_reason);
  EXPECT_FALSE(no_reason->suppression);
  EXPECT_NE(no_reason->error.find("suppression without a reason"), std::string::npos);
  auto empty_reason = parse_suppression("// rtcheck: allow(heap) reason:   ");
  ASSERT_TRUE(empty_reason);
  EXPECT_FALSE(empty_reason->suppression);
  auto unknown = parse_suppression("// rtcheck: allow(memory) reason: x");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->error.rfind("unknown category 'memory'", 0), 0u);
  auto garbled = parse_suppression("// rtcheck: ignore everything");
  ASSERT_TRUE(garbled);
  EXPECT_EQ(garbled->error.rfind("malformed suppression", 0), 0u);
  EXPECT_FALSE(parse_suppression("// rtcheck: allow(suppression) reason: x")->suppression);
}

TEST(Options, FilesEntriesAndCompilerArguments) {
  Options o;
  ASSERT_FALSE(parse_options({"a.cpp", "--entry", "step", "Ctrl::update", "b.h", "-p", "build", "--", "-DX"}, o));
  EXPECT_EQ(o.files, (std::vector<std::string>{"a.cpp", "b.h"}));
  EXPECT_EQ(o.entries, (std::vector<std::string>{"step", "Ctrl::update"}));
  EXPECT_EQ(o.database_dir, "build");
  EXPECT_EQ(o.compiler_args, (std::vector<std::string>{"-DX"}));
  Options defaults;
  ASSERT_FALSE(parse_options({"a.cpp"}, defaults));
  EXPECT_EQ(defaults.entries, kDefaultEntries);
  Options bad;
  EXPECT_EQ(parse_options({}, bad), "no input files");
  EXPECT_EQ(parse_options({"a.cpp", "--entry", "b.cpp"}, bad), "option '--entry' needs at least one name");
  EXPECT_EQ(parse_options({"a.cpp", "-x"}, bad), "unknown option '-x'");
  Options jobs;
  ASSERT_FALSE(parse_options({"-j", "3", "a.cpp"}, jobs));
  EXPECT_EQ(jobs.jobs, 3u);
  ASSERT_FALSE(parse_options({"-j4", "a.cpp"}, jobs));
  EXPECT_EQ(jobs.jobs, 4u);
  EXPECT_EQ(parse_options({"a.cpp", "-j0"}, bad), "option '-j' needs a number of jobs, not '0'");
  EXPECT_EQ(parse_options({"a.cpp", "-j", "many"}, bad), "option '-j' needs a number of jobs, not 'many'");
}

TEST(Rules, KnowsTheCLibraryAndTheStandardLibrary) {
  auto kind = [](Callee c) { return classify(c); };
  EXPECT_EQ(kind({"malloc", "", {}})->category, Category::kHeap);
  EXPECT_EQ(kind({"std::free", "", {}})->category, Category::kHeap);
  EXPECT_EQ(kind({"__gthrw_pthread_mutex_lock", "", {}})->category, Category::kBlocking);
  EXPECT_EQ(kind({"__printf_chk", "", {}})->reason, "printf family");
  EXPECT_EQ(kind({"std::__throw_length_error", "", {}})->category, Category::kException);
  EXPECT_EQ(kind({"std::basic_ostream::flush", "std::basic_ostream", {}})->reason, "stream I/O");
  EXPECT_EQ(kind({"std::operator<<", "", {"std::basic_ostream"}})->reason, "stream I/O");
  EXPECT_EQ(kind({"std::mutex::lock", "std::mutex", {}})->reason, "lock");
  EXPECT_FALSE(kind({"std::mutex::try_lock", "std::mutex", {}}));
  EXPECT_EQ(kind({"sqrt", "", {}})->kind, Verdict::kPure);
  EXPECT_EQ(kind({"atan2f", "", {}})->kind, Verdict::kPure);
  EXPECT_FALSE(kind({"sqrtx", "", {}}));
  EXPECT_FALSE(kind({"app::malloc", "", {}}));
  EXPECT_FALSE(kind({"Pool::free", "Pool", {}}));
  EXPECT_EQ(classify_without_body({"std::basic_string::_M_create", "std::basic_string", {}})->category,
            Category::kHeap);
  EXPECT_FALSE(classify_without_body({"vendor_filter", "", {}}));
}

// user step -> user helper -> std::vector::push_back -> _M_realloc -> new
//                                                    -> (cycle) _M_realloc
CallGraph sample() {
  CallGraph g;
  g.functions = {{"step", {"a.cpp", 1, 6}, true},
                 {"helper", {"a.cpp", 5, 6}, true},
                 {"std::vector::push_back", {"/usr/v.h", 10, 3}, false},
                 {"std::vector::_M_realloc", {"/usr/v.h", 20, 3}, false}};
  g.calls = {{0, 1, {"a.cpp", 2, 3}}, {1, 2, {"a.cpp", 6, 5}}, {2, 3, {"/usr/v.h", 11, 4}},
             {3, 3, {"/usr/v.h", 22, 4}}, {1, 2, {"a.cpp", 7, 5}}};
  g.hazards = {{3, Category::kHeap, "call to 'operator new'", "operator new", {"/usr/v.h", 21, 9}},
               {1, Category::kException, "'throw' expression", "throw", {"a.cpp", 8, 5}}};
  g.entries = {0};
  return g;
}

TEST(Analysis, SystemHazardsAreReportedAtEveryUserCall) {
  std::vector<Finding> f = analyse(sample());
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0].where, (Location{"a.cpp", 6, 5}));
  EXPECT_EQ(f[0].category, Category::kHeap);
  EXPECT_EQ(f[0].message, "heap allocation in 'std::vector::push_back': call to 'operator new'");
  ASSERT_EQ(f[0].chain.size(), 5u);
  EXPECT_EQ(f[0].chain[0].name, "step");
  EXPECT_EQ(f[0].chain[4].name, "operator new");
  EXPECT_EQ(f[1].where, (Location{"a.cpp", 6, 5}));
  EXPECT_EQ(f[1].category, Category::kRecursion);
  EXPECT_EQ(f[1].message, "recursion in 'std::vector::push_back': call cycle std::vector::_M_realloc -> "
                          "std::vector::_M_realloc");
  EXPECT_EQ(f[2].where, (Location{"a.cpp", 7, 5}));
  EXPECT_EQ(f[4].message, "exception: 'throw' expression");
  EXPECT_EQ(f[4].where, (Location{"a.cpp", 8, 5}));
}

TEST(Analysis, CyclesThroughUserCodeAreReportedThere) {
  CallGraph g;
  g.functions = {{"step", {"a.cpp", 1, 1}, true}, {"ping", {"a.cpp", 2, 1}, true}, {"pong", {"a.cpp", 3, 1}, true}};
  g.calls = {{0, 1, {"a.cpp", 1, 9}}, {1, 2, {"a.cpp", 2, 9}}, {2, 1, {"a.cpp", 3, 9}}};
  g.entries = {0};
  std::vector<Finding> f = analyse(g);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].message, "recursion: call cycle pong -> ping -> pong");
  EXPECT_EQ(f[0].where, (Location{"a.cpp", 2, 9}));
}

TEST(Report, SuppressionsChainsAndSummary) {
  Report report;
  report.add(sample());
  report.add(sample());  // a second translation unit with the same header
  report.add_suppression({"a.cpp", 7, 1}, *parse_suppression("// rtcheck: allow(exception) reason: test"));
  report.add_suppression({"a.cpp", 5, 8}, *parse_suppression("// rtcheck: allow(heap, recursion) reason: test"));
  report.add_suppression({"a.cpp", 9, 1}, *parse_suppression("// rtcheck: allow(heap)"));
  std::ostringstream out;
  Summary s = report.print(out, 1, 4);
  EXPECT_EQ(out.str(),
            "a.cpp:9:1: error: suppression without a reason: add 'reason: ...' saying why this is safe in real time "
            "[rt-suppression]\n"
            "a.cpp:7:5: error: heap allocation in 'std::vector::push_back': call to 'operator new' [rt-heap]\n"
            "a.cpp:1:6: note: call chain: step -> helper (2:3) -> std::vector::push_back (7:5) -> "
            "std::vector::_M_realloc (/usr/v.h:11:4) -> operator new (21:9)\n"
            "a.cpp:7:5: error: recursion in 'std::vector::push_back': call cycle std::vector::_M_realloc -> "
            "std::vector::_M_realloc [rt-recursion]\n"
            "a.cpp:1:6: note: call chain: step -> helper (2:3) -> std::vector::push_back (7:5) -> "
            "std::vector::_M_realloc (/usr/v.h:11:4) -> std::vector::_M_realloc (22:4)\n"
            "rtcheck: 1 entry point, 4 functions checked: 3 errors, 0 warnings, 0 unverified, 3 suppressed\n");
  EXPECT_EQ(s.errors, 3);
  EXPECT_EQ(s.suppressed, 3);
}

}  // namespace
}  // namespace bondc::rtcheck
