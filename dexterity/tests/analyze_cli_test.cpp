// The `bondc analyze` command line through the real binary: exit codes (0 ok,
// 1 bad input, 2 usage), exact messages for bad input, one golden report
// (BONDC_UPDATE_GOLDEN=1 rewrites it), JSON that parses, trajectory files.

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status = -1;
  std::string out;  // stdout and stderr
};

CliRun shell(const std::string& command) {
  const std::string cmd = "cd '" BONDC_SOURCE_DIR "' && " + command + " 2>&1";
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf;
  std::size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

CliRun analyze(const std::string& args) { return shell("'" BONDC_EXE "' analyze " + args); }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// theta = (pi/9, pi/4, pi/3) of appendix A.2, to 17 digits.
const std::string kPlanar = "models/robots/planar_3r.urdf --q 0.3490658503988659,0.78539816339744828,1.0471975511965976";

TEST(AnalyzeCli, HelpAndUsageErrors) {
  const CliRun help = analyze("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_EQ(help.out.rfind("usage: bondc analyze ROBOT --q VALUES", 0), 0u) << help.out;
  EXPECT_EQ(shell("'" BONDC_EXE "' --help").out.find("analyze ROBOT --q VALUES") != std::string::npos, true);
  EXPECT_EQ(analyze("models/robots/planar_3r.urdf").out,
            "bondc: error: give either --q VALUES or --trajectory CSV\nrun 'bondc analyze --help' for usage\n");
  EXPECT_EQ(analyze("models/robots/planar_3r.urdf").status, 2);
  EXPECT_EQ(analyze(kPlanar + " --bogus").status, 2);
  EXPECT_EQ(analyze("models/robots/planar_3r.urdf --q 0.1,zero,0.3").out,
            "bondc: error: --q takes comma-separated numbers, not '0.1,zero,0.3'\n"
            "run 'bondc analyze --help' for usage\n");
  EXPECT_EQ(analyze(kPlanar + " --direction 0,0,0").status, 2);
  EXPECT_EQ(analyze(kPlanar + " --json -o out").status, 2);
}

TEST(AnalyzeCli, BadInputIsAUserError) {
  const CliRun length = analyze("models/robots/planar_3r.urdf --q 0.1,0.2");
  EXPECT_EQ(length.status, 1);
  EXPECT_EQ(length.out,
            "bondc: error: --q has 2 values but robot 'planar_3r' has 3 joints (joint1, joint2, joint3)\n");
  const CliRun frame = analyze(kPlanar + " --frame tipp");
  EXPECT_EQ(frame.status, 1);
  EXPECT_EQ(frame.out, "bondc: error: robot 'planar_3r' has no link or frame 'tipp'\nnote: did you mean 'tip'?\n");
  const CliRun urdf = analyze("no/such.urdf --q 0");
  EXPECT_EQ(urdf.status, 1);
  EXPECT_EQ(urdf.out.rfind("no/such.urdf: error:", 0), 0u) << urdf.out;
  const CliRun coords = analyze(kPlanar + " --joint-coords dexterity/tests/data/bad.coords");
  EXPECT_EQ(coords.status, 1);
  EXPECT_EQ(coords.out,
            "dexterity/tests/data/bad.coords:2:27: error: unknown unit 'metre' [unknown-unit]\n"
            "joint3: 1.0 * sin(theta) [metre]\n"
            "                          ^~~~~\n"
            "note: units: rad, deg, m, cm, mm\n"
            "1 error generated.\n");
  const CliRun missing = analyze(kPlanar + " --tasks no/such.tasks");
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.out.rfind("bondc: error: cannot open 'no/such.tasks'", 0), 0u) << missing.out;
}

TEST(AnalyzeCli, SingularChartIsReportedAtItsDefinition) {
  const CliRun r = analyze("models/robots/planar_3r.urdf --q 0.1,0.2,1.5707963267948966"
                        " --joint-coords models/analysis/planar_3r_set3.coords");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out.rfind("models/analysis/planar_3r_set3.coords:5:9: error: the coordinate '1.0 * sin(theta)' "
                        "of joint 'joint3' is singular at theta = 1.5708",
                        0),
            0u)
      << r.out;
}

TEST(AnalyzeCli, SingularConfigurationIsReportedWithDirections) {
  const CliRun r = analyze("models/robots/planar_3r.urdf --q 0,0,0 --direction 1,0,0");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("  rank 2 of 3 (min of 6 task dimensions and 3 joints)\n"
                       "warning: singular configuration: the frame has lost 1 direction of motion it has elsewhere\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("    (1, 0, 0, 0, 0, 0)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("m_u = unbounded: the frame cannot move along u here"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(r.out.find("inf"), std::string::npos);
}

TEST(AnalyzeCli, GoldenReportOfAppendixA2SetThree) {
  const CliRun r = analyze(kPlanar + " --joint-coords models/analysis/planar_3r_set3.coords --direction 1,0,0");
  ASSERT_EQ(r.status, 0) << r.out;
  const fs::path golden = fs::path(BONDC_SOURCE_DIR) / "dexterity/tests/golden/planar_3r_a2_set3.txt";
  if (std::getenv("BONDC_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(golden, std::ios::binary) << r.out;
    GTEST_SKIP() << "updated " << golden;
  }
  EXPECT_EQ(r.out, read(golden));
}

TEST(AnalyzeCli, JsonParses) {
  const CliRun r = shell("'" BONDC_EXE "' analyze models/robots/iiwa14.urdf --q 0.3,0.5,-0.2,-1.4,0.4,0.8,0.1 --json"
                      " --tasks models/analysis/iiwa14.tasks --direction 0,0,1 | python3 -c \"import json, sys; "
                      "d = json.load(sys.stdin); print(d['robot'], len(d['Lambda_inv']), d['rank']['rank'], "
                      "len(d['tasks']), d['reflected_mass']['unbounded'])\"");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "iiwa14 6 6 3 False\n");
}

TEST(AnalyzeCli, TrajectoryWritesCsv) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_analyze_" + std::to_string(::getpid()));
  const CliRun r = analyze("models/robots/iiwa14.urdf --trajectory models/analysis/iiwa14_line.csv"
                        " --tasks models/analysis/iiwa14.tasks --direction 1,0,0 -o " + dir.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.rfind("analysed 41 samples from 0 s to 2 s, 0 singular; wrote ", 0), 0u) << r.out;
  std::ifstream frame(dir / "frame.csv");
  std::string header, line;
  std::getline(frame, header);
  EXPECT_EQ(header.rfind("time,q_iiwa_joint_1,", 0), 0u);
  EXPECT_NE(header.find(",eps_lambda1,"), std::string::npos);
  int rows = 0;
  while (std::getline(frame, line)) ++rows;
  EXPECT_EQ(rows, 41);
  std::ifstream tasks(dir / "tasks.csv");
  std::getline(tasks, header);
  EXPECT_EQ(header, "time,task,priority,kind,k,value,unbounded,conflict,ux,uy,uz,threshold");
  rows = 0;
  while (std::getline(tasks, line)) ++rows;
  EXPECT_EQ(rows, 41 * 9);  // two translational tasks and one rotational, three directions each
  fs::remove_all(dir);
}

TEST(AnalyzeCli, BadTrajectoryRowsArePositioned) {
  const CliRun r = analyze("models/robots/planar_3r.urdf --trajectory dexterity/tests/data/bad_trajectory.csv -o "
                        "/tmp/unused");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out,
            "dexterity/tests/data/bad_trajectory.csv:3:9: error: 'x' is not a number [bad-number]\n"
            "0.1, 0, x, 0\n"
            "        ^\n"
            "dexterity/tests/data/bad_trajectory.csv:4:9: error: expected 4 columns (time, joint1, joint2, joint3),"
            " found 3 [column-count]\n"
            "0.2, 0, 0\n"
            "        ^\n"
            "dexterity/tests/data/bad_trajectory.csv:6:1: error: time 0.05 s does not follow the previous sample's"
            " [time-order]\n"
            "0.05, 0, 0, 0\n"
            "^~~~\n"
            "3 errors generated.\n");
}

}  // namespace
