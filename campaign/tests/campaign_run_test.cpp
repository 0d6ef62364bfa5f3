// Campaigns end to end on the Panda energy budget (tests/campaigns/
// small.toml, 12 short runs), from outside the repository: two MPI ranks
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
#include <vector>

#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;

const bondc::testing::ScratchDir& g_work = bondc::testing::scratch_dir("bondc_campaigns");
fs::path work_dir() { return g_work.path(); }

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
  // OpenMPI's plugins leak at MPI_Finalize and are unloaded before
  // LeakSanitizer can name them: no leak check under mpirun (the address
  // and UB checks stay; a release build ignores the variable).
  std::string launcher;
  if (ranks > 0)
    launcher = std::string("ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 '") + BONDC_MPIRUN +
               "' --allow-run-as-root --oversubscribe -np " + std::to_string(ranks) + " ";
  const std::string command = "cd '" + work_dir().string() + "' && " + launcher + "'" + BONDC_EXE + "' campaign " +
                              args + " >'" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read(log)};
}

const std::string kSmall = std::string(BONDC_SOURCE_DIR) + "/tests/campaigns/small.toml";

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// Starts `bondc campaign ARGS...` in the work directory and kills it once
// `rows` holds `runs` finished runs; false if it ended before.
bool kill_after(const fs::path& rows, int runs, const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (::chdir(work_dir().c_str()) != 0) ::_exit(127);
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    std::vector<char*> argv{const_cast<char*>(BONDC_EXE), const_cast<char*>("campaign")};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(BONDC_EXE, argv.data());
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (lines(read(rows)) < runs + 1 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status);
}

// One test, so that the single-rank campaign the others are compared with
// runs once.
TEST(Campaign, TwoRanksAndAKilledResumedCampaignGiveTheSingleRankResult) {
  const Outcome r = campaign(kSmall + " --out one --no-plots");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("campaign small: 12 runs, 0 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pass max_l_c <= 1.01 * L_max"), std::string::npos) << r.out;
  const std::string one = read(work_dir() / "one/results.csv");
  ASSERT_EQ(lines(one), 13);  // header and 12 runs

  const Outcome two = campaign(kSmall + " --out two --no-plots", 2);
  ASSERT_EQ(two.status, 0) << two.out;
  EXPECT_NE(two.out.find("on 2 ranks"), std::string::npos) << two.out;
  EXPECT_EQ(read(work_dir() / "two/results.csv"), one);
  // Both ranks took runs (the counter hands them out as they are free).
  const std::string timing = read(work_dir() / "two/timing.csv");
  EXPECT_NE(timing.find(",0,"), std::string::npos) << timing;
  EXPECT_NE(timing.find(",1,"), std::string::npos) << timing;

  // Killed once 4 runs have finished: no chance to write anything more.
  const fs::path rows = work_dir() / "killed/rows/rank-0.csv";
  ASSERT_TRUE(kill_after(rows, 4, {kSmall, "--out", "killed", "--no-plots"})) << "it ended before it was killed";
  const int finished = lines(read(rows)) - 1;
  ASSERT_GE(finished, 4);
  ASSERT_LT(finished, 12);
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
                      << "[[dimension]]\nkey = 'control.duration'\nvalues = ['0.2 s']\n"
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
  EXPECT_EQ(lines(read(work_dir() / "strict/run-0/run.csv")), 202);  // header, 0.2 s at 1 ms, both ends
}

}  // namespace
