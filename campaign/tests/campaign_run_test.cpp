// Campaigns end to end on the Panda energy budget (tests/campaigns/
// small.toml, 20 short runs), from outside the repository: two MPI ranks
// give the single rank's results.csv byte for byte; a campaign killed
// midway and resumed gives the uninterrupted one's; a failed run is
// recorded and does not stop the campaign; an exceeded limit names the
// worst runs and the command that reruns one alone, which works.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace {

namespace fs = std::filesystem;

fs::path work_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("bondc_campaigns_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Outcome {
  int status = -1;
  std::string out;
};

// `bondc campaign ARGS` in the work directory, optionally under mpirun.
Outcome campaign(const std::string& args, int ranks = 0) {
  const fs::path log = work_dir() / "log";
  std::string launcher;
  if (ranks > 0) launcher = std::string("'") + BONDC_MPIRUN + "' --allow-run-as-root --oversubscribe -np " +
                            std::to_string(ranks) + " ";
  const std::string command = "cd '" + work_dir().string() + "' && " + launcher + "'" + BONDC_EXE + "' campaign " +
                              args + " >'" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(log)};
}

const std::string kSmall = std::string(BONDC_SOURCE_DIR) + "/tests/campaigns/small.toml";

// The uninterrupted single-rank run, once.
const std::string& single_rank_results() {
  static const std::string results = [] {
    const Outcome r = campaign(kSmall + " --out one --no-plots");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_NE(r.out.find("campaign small: 20 runs, 0 failed"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("pass max_l_c <= 1.01 * L_max"), std::string::npos) << r.out;
    return read(work_dir() / "one/results.csv");
  }();
  return results;
}

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(Campaign, TwoMpiRanksGiveTheSingleRankResult) {
  const std::string& one = single_rank_results();
  ASSERT_EQ(lines(one), 21);  // header and 20 runs
  const Outcome two = campaign(kSmall + " --out two --no-plots", 2);
  ASSERT_EQ(two.status, 0) << two.out;
  EXPECT_NE(two.out.find("on 2 ranks"), std::string::npos) << two.out;
  EXPECT_EQ(read(work_dir() / "two/results.csv"), one);
  // Both ranks took runs (the counter hands them out as they are free).
  const std::string timing = read(work_dir() / "two/timing.csv");
  EXPECT_NE(timing.find(",0,"), std::string::npos) << timing;
  EXPECT_NE(timing.find(",1,"), std::string::npos) << timing;
}

TEST(Campaign, KilledMidwayAndResumedGivesTheUninterruptedResult) {
  const std::string& one = single_rank_results();
  const fs::path rows = work_dir() / "killed/rows/rank-0.csv";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::chdir(work_dir().c_str());
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl(BONDC_EXE, BONDC_EXE, "campaign", kSmall.c_str(), "--out", "killed", "--no-plots", nullptr);
    ::_exit(127);
  }
  // Killed once 6 runs have finished: no chance to write anything more.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (lines(read(rows)) < 7 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the campaign ended before it was killed";
  const int finished = lines(read(rows)) - 1;
  ASSERT_GE(finished, 6);
  ASSERT_LT(finished, 20);
  // Without --resume the rows are not overwritten.
  const Outcome refused = campaign(kSmall + " --out killed --no-plots");
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.out.find("--resume"), std::string::npos) << refused.out;
  const Outcome resumed = campaign(kSmall + " --out killed --no-plots --resume");
  ASSERT_EQ(resumed.status, 0) << resumed.out;
  EXPECT_NE(resumed.out.find(std::to_string(finished) + " done before"), std::string::npos) << resumed.out;
  EXPECT_EQ(read(work_dir() / "killed/results.csv"), one);
}

TEST(Campaign, FailedRunsAndExceededLimitsAreReportedWithTheRerunCommand) {
  const fs::path file = work_dir() / "strict.toml";
  std::ofstream(file) << "scenario = '" << BONDC_SOURCE_DIR << "/models/scenarios/panda_energy_budget.toml'\n"
                      << "[[dimension]]\nkey = 'control.duration'\nvalues = ['0.3 s']\n"
                      << "[[dimension]]\nkey = 'plane[0].link'\nvalues = ['panda_link8', 'no_such_link']\n"
                      << "[[limit]]\nmetric = 'min_plant_balance'\nat_least = 1\n";
  const Outcome r = campaign("strict.toml --no-plots");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("2 runs, 1 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("run 1 failed: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no link 'no_such_link'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL min_plant_balance >= 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rerun alone: bondc campaign strict.toml --run 0"), std::string::npos) << r.out;
  EXPECT_NE(read(work_dir() / "strict/summary.md").find("| 1 | "), std::string::npos);
  const Outcome alone = campaign("strict.toml --run 0 --no-plots");
  EXPECT_EQ(alone.status, 0) << alone.out;
  EXPECT_EQ(lines(read(work_dir() / "strict/run-0/run.csv")), 302);  // header, 0.3 s at 1 ms, both ends
}

}  // namespace
