// The command-line contract: exit codes (0 ok, 1 errors in the model,
// 2 usage), help for every command, and the outputs of causality and dot.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int status;
  std::string out;  // stdout and stderr
};

CliRun run_bondc(const std::string& args) {
  std::string cmd = std::string("cd '") + BONDC_SOURCE_DIR + "' && '" + BONDC_EXE + "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  CliRun r{-1, ""};
  if (!p) return r;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  int status = pclose(p);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run_bondc("").status, 2);
  EXPECT_EQ(run_bondc("frobnicate x.bg").status, 2);
  EXPECT_EQ(run_bondc("check --bogus models/bondgraphs/rc_circuit.bg").status, 2);
  EXPECT_EQ(run_bondc("check").status, 2);
  EXPECT_EQ(run_bondc("dot models/bondgraphs/rc_circuit.bg").status, 2);  // no -o
  CliRun r = run_bondc("check --error-limit lots models/bondgraphs/rc_circuit.bg");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--error-limit takes a number"), std::string::npos);
}

TEST(Cli, HelpForEveryCommand) {
  for (const char* cmd : {"", "check ", "causality ", "dot ", "report "}) {
    CliRun r = run_bondc(std::string(cmd) + "--help");
    EXPECT_EQ(r.status, 0) << cmd;
    EXPECT_NE(r.out.find("usage: bondc"), std::string::npos) << cmd;
  }
  EXPECT_EQ(run_bondc("--version").out, "bondc 0.1.0\n");
}

TEST(Cli, CheckExitCodes) {
  CliRun ok = run_bondc("check models/bondgraphs/rc_circuit.bg");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(ok.out, "");
  EXPECT_EQ(run_bondc("check tests/diagnostics/undefined-name.bg").status, 1);
  CliRun missing = run_bondc("check no/such/file.bg");
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.out.find("bondc: error: cannot open 'no/such/file.bg'"), std::string::npos);
}

TEST(Cli, PassivityVerdictsAndExitCodes) {
  CliRun passive = run_bondc("passivity models/bondgraphs/mass_spring_damper.bg");
  EXPECT_EQ(passive.status, 0) << passive.out;
  EXPECT_NE(passive.out.find("\nverdict: passive\n"), std::string::npos) << passive.out;
  CliRun guarded = run_bondc("passivity --require-passive models/bondgraphs/tank_guarded_spring.bg");
  EXPECT_EQ(guarded.status, 0) << guarded.out;
  EXPECT_NE(guarded.out.find("verdict: passive-with-guard (energy tank T)"), std::string::npos) << guarded.out;
  // not-proved is a result, not an error, unless passivity is required.
  EXPECT_EQ(run_bondc("passivity tests/passivity/negative-resistance.bg").status, 0);
  CliRun required = run_bondc("passivity --require-passive tests/passivity/negative-resistance.bg");
  EXPECT_EQ(required.status, 1);
  EXPECT_NE(required.out.find("[passivity-negative-resistance]"), std::string::npos) << required.out;
  CliRun json = run_bondc("passivity --json models/bondgraphs/rc_circuit.bg");
  ASSERT_EQ(json.status, 0) << json.out;
  EXPECT_EQ(json.out.front(), '{');
  EXPECT_NE(json.out.find("\"verdict\": \"passive\""), std::string::npos);
  EXPECT_EQ(run_bondc("passivity tests/diagnostics/undefined-name.bg").status, 1);
  EXPECT_EQ(run_bondc("passivity").status, 2);
  CliRun help = run_bondc("passivity --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--require-passive"), std::string::npos);
}

TEST(Cli, CausalityJson) {
  CliRun r = run_bondc("causality --json models/bondgraphs/rc_circuit.bg");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_NE(r.out.find("\"effort_set_by\""), std::string::npos);
  EXPECT_NE(r.out.find("\"causality\": \"integral\""), std::string::npos);
}

TEST(Cli, DotWritesSourceAndRendersSvg) {
  fs::path dir = fs::temp_directory_path() / ("bondc_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CliRun dot = run_bondc("dot models/bondgraphs/rigid_inertias.bg -o " + (dir / "m.dot").string());
  ASSERT_EQ(dot.status, 0) << dot.out;
  std::ifstream in(dir / "m.dot");
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("// bond graph of model", 0), 0u);
  CliRun svg = run_bondc("dot models/bondgraphs/rigid_inertias.bg -o " + (dir / "m.svg").string());
  ASSERT_EQ(svg.status, 0) << svg.out;
  std::ifstream s(dir / "m.svg");
  std::string content((std::istreambuf_iterator<char>(s)), std::istreambuf_iterator<char>());
  EXPECT_NE(content.find("<svg"), std::string::npos);
  EXPECT_EQ(run_bondc("dot models/bondgraphs/rc_circuit.bg -o " + (dir / "m.xyz").string()).status, 1);
  fs::remove_all(dir);
}

TEST(Cli, ReportOnBundledModels) {
  fs::path dir = fs::temp_directory_path() / ("bondc_report_" + std::to_string(::getpid()));
  CliRun r = run_bondc("report models/bondgraphs -o " + dir.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("0 with errors"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rigid_inertias.svg [derivative-causality]"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir / "quarter_car.svg"));
  // A failing model is counted, its errors follow the table, the exit is 1.
  CliRun bad = run_bondc("report models/bondgraphs/rc_circuit.bg tests/diagnostics/unit-mismatch.bg -o " + dir.string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("unit-mismatch.bg                  errors: 1 (below)"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("1 with errors"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("error: 'gravity' needs effort unit"), std::string::npos) << bad.out;
  fs::remove_all(dir);
}

}  // namespace

namespace {

// bondc simulate compiles the generated code with the system compiler,
// loads it and writes the CSV; bad inputs are user errors, bad flags usage.
// A controller model generates its header and source, its robot's, and
// the kernels for its joint count when it uses them (the superposition's
// dampers do); simulating it is refused with what to do instead (no
// internal error), exit code 1.
TEST(Cli, ControllerModelsGenerateTheirRobotsCodeAndAreNotSimulated) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_cli_ctl_" + std::to_string(::getpid()));
  CliRun g = run_bondc("generate models/bondgraphs/controllers/ch3_line_superposition.bg -o " + dir.string());
  ASSERT_EQ(g.status, 0) << g.out;
  std::set<std::string> written;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) written.insert(e.path().filename().string());
  EXPECT_EQ(written, (std::set<std::string>{"bondc_kernels_7.cpp", "bondc_kernels_7.h", "bondc_kernels_7_damping.cpp",
                                            "bondc_robot_iiwa14.cpp", "bondc_robot_iiwa14.h", "bondc_task_kernels.cpp",
                                            "bondc_task_kernels.h", "ch3_line_superposition.cpp",
                                            "ch3_line_superposition.h"}));
  fs::remove_all(dir);
  CliRun s = run_bondc("simulate models/bondgraphs/controllers/ch3_line_superposition.bg --t-end 0.1 --dt-out 0.01 "
                   "--out " + (dir / "x.csv").string());
  EXPECT_EQ(s.status, 1) << s.out;
  EXPECT_NE(s.out.find("bondc experiment"), std::string::npos) << s.out;
  EXPECT_EQ(s.out.find("internal"), std::string::npos) << s.out;
}

std::string slurp_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
}

// Controllers of one robot, generated apart, write its header and source
// byte for byte the same (whatever frames, gravity and kernels they use),
// so that generated into one directory they share them; the kernels come
// for the controller's joint count, 6 for a 6-joint arm.
TEST(Cli, ControllersOfOneRobotShareItsFiles) {
  const fs::path base = fs::temp_directory_path() / ("bondc_cli_share_" + std::to_string(::getpid()));
  const std::vector<std::string> controllers = {"models/bondgraphs/controllers/joint_impedance.bg",
                                                "models/bondgraphs/controllers/ch3_circle_shaping.bg",
                                                "tests/install/arm_gravity.bg"};
  for (std::size_t k = 0; k < controllers.size(); ++k)
    ASSERT_EQ(run_bondc("generate " + controllers[k] + " -o " + (base / std::to_string(k)).string()).status, 0);
  for (const char* file : {"bondc_robot_iiwa14.h", "bondc_robot_iiwa14.cpp"}) {
    const std::string first = slurp_file(base / "0" / file);
    EXPECT_NE(first.find("bondc::controllers::robots::iiwa14"), std::string::npos) << file;
    for (std::size_t k = 1; k < controllers.size(); ++k)
      EXPECT_TRUE(slurp_file(base / std::to_string(k) / file) == first) << controllers[k] << ": " << file;
  }
  EXPECT_FALSE(fs::exists(base / "0" / "bondc_kernels_7.h"));  // joint impedance needs none
  EXPECT_TRUE(fs::exists(base / "1" / "bondc_kernels_7.h"));
  ASSERT_EQ(run_bondc("generate tests/install/arm6_hold.bg -o " + (base / "6").string()).status, 0);
  for (const char* file : {"bondc_kernels_6.h", "bondc_kernels_6.cpp", "bondc_kernels_6_damping.cpp",
                           "bondc_task_kernels.h", "bondc_task_kernels.cpp", "bondc_robot_arm6.h",
                           "bondc_robot_arm6.cpp"})
    EXPECT_TRUE(fs::exists(base / "6" / file)) << file;
  EXPECT_NE(slurp_file(base / "6" / "arm6_hold.cpp").find("#include \"bondc_kernels_6.h\""), std::string::npos);
  EXPECT_TRUE(slurp_file(base / "6" / "bondc_task_kernels.cpp") == slurp_file(base / "1" / "bondc_task_kernels.cpp"));
  fs::remove_all(base);
}

// --shared-sources lists the shared sources a controller needs, one
// #include each, for bondc_generate().
TEST(Cli, GenerateListsTheSharedSources) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_cli_list_" + std::to_string(::getpid()));
  const fs::path list = dir / "list.inc";
  ASSERT_EQ(run_bondc("generate --shared-sources " + list.string() + " tests/install/arm6_hold.bg -o " + dir.string())
                .status,
            0);
  EXPECT_EQ(slurp_file(list),
            "// The shared sources tests/install/arm6_hold.bg needs (bondc generate).\n"
            "#include \"bondc_robot_arm6.cpp\"\n#include \"bondc_kernels_6.cpp\"\n"
            "#include \"bondc_kernels_6_damping.cpp\"\n#include \"bondc_task_kernels.cpp\"\n");
  fs::remove_all(dir);
}

TEST(Cli, SimulateWritesTheCsvAndTheEnergyBalance) {
  fs::path csv = fs::temp_directory_path() / ("bondc_cli_sim_" + std::to_string(::getpid()) + ".csv");
  CliRun r = run_bondc("simulate models/bondgraphs/mass_spring_damper.bg --t-end 0.5 --dt-out 0.01 "
                   "--input 'F=10*sin(2*pi*t)' --param c=4 --out " + csv.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("energy balance"), std::string::npos) << r.out;
  std::ifstream f(csv);
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "t,mass_p,spring_x,e_y_push,f_y_push,H,P_push,P_diss,E_supplied,E_dissipated");
  int rows = 0;
  for (std::string line; std::getline(f, line);) ++rows;
  EXPECT_EQ(rows, 51);
  fs::remove(csv);
  EXPECT_EQ(run_bondc("simulate models/bondgraphs/mass_spring_damper.bg --t-end 1 --dt-out 0.1 --input G=1 "
                  "--out " + csv.string()).status, 1);
  EXPECT_EQ(run_bondc("simulate models/bondgraphs/mass_spring_damper.bg --t-end 1 --dt-out 0.1 --input 'F=sin(' "
                  "--out " + csv.string()).status, 1);
  EXPECT_EQ(run_bondc("simulate models/bondgraphs/mass_spring_damper.bg --t-end -1 --dt-out 0.1 --out x.csv").status, 2);
  EXPECT_EQ(run_bondc("simulate models/bondgraphs/mass_spring_damper.bg --t-end 1 --dt-out 0.1").status, 2);
  fs::remove(csv);
}

// A time grid that cannot be integrated is a usage error before anything
// is compiled; no run reports a balance over an interval it did not cover.
TEST(Cli, SimulateRefusesTimeGridsItCannotIntegrate) {
  for (const char* grid : {"--t-end inf --dt-out 0.1", "--t-end 1 --dt-out inf", "--t-end nan --dt-out 0.1",
                           "--t-end 1 --dt-out 1e-300", "--t-end 1e300 --dt-out 1", "--t-end 1e300 --dt-out 1e-20",
                           "--t-end 1 --dt-out 0.1 --rtol inf"}) {
    CliRun r = run_bondc(std::string("simulate models/bondgraphs/mass_spring_damper.bg ") + grid + " --out x.csv");
    EXPECT_EQ(r.status, 2) << grid << "\n" << r.out;
    EXPECT_EQ(r.out.find("simulated"), std::string::npos) << grid << "\n" << r.out;
    EXPECT_EQ(r.out.find("energy balance"), std::string::npos) << grid << "\n" << r.out;
  }
  CliRun r = run_bondc("simulate models/bondgraphs/mass_spring_damper.bg --t-end 1 --dt-out 1e-300 --out x.csv");
  EXPECT_NE(r.out.find("output rows"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists("x.csv"));
}

// The compiled model is cached by what goes into it: a second run of an
// unchanged model does not invoke the compiler, parameter values (read at
// run time) do not matter, a changed model compiles the units that see the
// change (its objects are cached one by one) and --no-cache all of them.
TEST(Cli, SimulateReusesTheCompiledModelUntilItChanges) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_cli_cache_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path log = dir / "compiler-calls", cxx = dir / "cxx";
  std::ofstream(cxx) << "#!/bin/sh\necho call >> '" << log.string() << "'\nexec c++ \"$@\"\n";
  fs::permissions(cxx, fs::perms::owner_all);
  const fs::path model = dir / "msd.bg";
  fs::copy_file(fs::path(BONDC_SOURCE_DIR) / "models/bondgraphs/mass_spring_damper.bg", model);
  ::setenv("CXX", cxx.c_str(), 1);
  ::setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
  auto calls = [&] {
    std::ifstream in(log);
    int n = 0;
    for (std::string line; std::getline(in, line);) ++n;
    return n;
  };
  const std::string run = "simulate " + model.string() + " --t-end 0.1 --dt-out 0.01 --out " + (dir / "x.csv").string();
  EXPECT_EQ(run_bondc(run).status, 0);
  // One build: a compiler call per source (model.cpp, inputs.cpp), one link.
  const int build = calls();
  EXPECT_EQ(build, 3);
  CliRun again = run_bondc(run);
  EXPECT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("energy balance"), std::string::npos) << again.out;
  EXPECT_EQ(run_bondc(run + " --param c=4").status, 0);
  EXPECT_EQ(calls(), build);
  {
    std::ifstream in(model);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("800  in"), 3, "900");  // the default of k
    std::ofstream(model) << text;
  }
  EXPECT_EQ(run_bondc(run).status, 0);
  // model.cpp holds the default and is compiled again; inputs.cpp, which
  // does not include it, comes from the cache; one link.
  EXPECT_EQ(calls(), build + 2);
  EXPECT_EQ(run_bondc(run + " --no-cache").status, 0);
  EXPECT_EQ(calls(), 2 * build + 2);
  ::unsetenv("CXX");
  ::unsetenv("XDG_CACHE_HOME");
  fs::remove_all(dir);
}

// bondc_generate() declares a plant's .h and .cpp, a controller's .h:
// --expect makes a model listed as the wrong kind an error that says so.
TEST(Cli, GenerateChecksTheExpectedKind) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_cli_expect_" + std::to_string(::getpid()));
  const std::string controller = "models/bondgraphs/controllers/joint_impedance.bg";
  const std::string plant = "models/bondgraphs/rc_circuit.bg";
  EXPECT_EQ(run_bondc("generate --expect controller " + controller + " -o " + dir.string()).status, 0);
  EXPECT_EQ(run_bondc("generate --expect model " + plant + " -o " + dir.string()).status, 0);
  CliRun wrong = run_bondc("generate --expect model " + controller + " -o " + dir.string());
  EXPECT_EQ(wrong.status, 1);
  EXPECT_NE(wrong.out.find("is a controller model"), std::string::npos) << wrong.out;
  EXPECT_NE(wrong.out.find("list controllers after the keyword CONTROLLERS"), std::string::npos) << wrong.out;
  CliRun other = run_bondc("generate --expect controller " + plant + " -o " + dir.string());
  EXPECT_EQ(other.status, 1);
  EXPECT_NE(other.out.find("is a plant model"), std::string::npos) << other.out;
  EXPECT_EQ(run_bondc("generate --expect robot " + plant + " -o " + dir.string()).status, 2);
  fs::remove_all(dir);
}

// A controller element named like a variable of the generated step() (here
// M, for M(q)) is refused with the reason, instead of generating code that
// does not compile.
TEST(Cli, GenerateRefusesAControllerElementNamedLikeAStepVariable) {
  const fs::path dir = fs::temp_directory_path() / ("bondc_cli_step_name_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ifstream in("models/bondgraphs/controllers/ch3_line_nullspace.bg");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = std::regex_replace(text, std::regex("\\bflange\\b"), "M");
  text = std::regex_replace(text, std::regex("urdf\\(\"[^\"]*\"\\)"),
                            "urdf(\"" + (fs::current_path() / "models/robots/iiwa14.urdf").string() + "\")");
  std::ofstream(dir / "m.bg") << text;
  CliRun g = run_bondc("generate " + (dir / "m.bg").string() + " -o " + (dir / "out").string());
  EXPECT_EQ(g.status, 1) << g.out;
  EXPECT_NE(g.out.find("element 'M' is spelled 'M' in C++, a name the generated step() declares itself; rename it"),
            std::string::npos)
      << g.out;
  EXPECT_FALSE(fs::exists(dir / "out" / "m.cpp"));
  fs::remove_all(dir);
}

TEST(Cli, EquationsAndGenerate) {
  CliRun eq = run_bondc("equations models/bondgraphs/rigid_inertias.bg");
  EXPECT_EQ(eq.status, 0) << eq.out;
  EXPECT_NE(eq.out.find("'load' is in derivative causality"), std::string::npos) << eq.out;
  CliRun json = run_bondc("equations --json models/bondgraphs/mass_spring_damper.bg");
  EXPECT_EQ(json.status, 0);
  EXPECT_NE(json.out.find("\"form\": \"ode\""), std::string::npos) << json.out;
  EXPECT_EQ(run_bondc("generate models/bondgraphs/rc_circuit.bg").status, 2);
}

}  // namespace

namespace {

// Coulomb friction is not linear although GiNaC differentiates sign(f) to 0:
// the pH matrix form must not show it as R = 0.
TEST(Cli, EquationsKeepNonlinearFrictionOutOfR) {
  fs::path bg = fs::temp_directory_path() / ("bondc_coulomb_" + std::to_string(::getpid()) + ".bg");
  std::ofstream(bg) << "model Coulomb {\n  param m: kg = 1;\n  param Fc: N = 2;\n  param F0: N = 1;\n"
                       "  Se push { e = F0; }\n  I mass { state p: N*s = 0; H = p^2 / (2 * m); }\n"
                       "  R fric { e = Fc * sign(f); }\n  1 v;\n  bond push -> v -> mass;\n  bond v -> fric;\n}\n";
  CliRun r = run_bondc("equations " + bg.string());
  fs::remove(bg);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("the law of 'fric' is not linear"), std::string::npos) << r.out;
}

}  // namespace

TEST(Cli, InputsThatAreNoRegularFileAreErrorsNotAborts) {
  // Exit 1 with a message for the model, an analysed URDF and the files of
  // analyze; /dev/zero used to abort analyze with std::bad_alloc.
  for (const char* cmd : {"check /dev/zero", "passivity /dev/zero", "analyze /dev/zero --q 0",
                          "analyze models/robots/planar_2link.urdf --q 0,0 --tasks /dev/zero"}) {
    const CliRun r = run_bondc(cmd);
    EXPECT_EQ(r.status, 1) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("/dev/zero"), std::string::npos) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("not a regular file (a device, a FIFO or a socket)"), std::string::npos) << cmd << "\n"
                                                                                                 << r.out;
  }
  for (const char* cmd : {"check models/robots", "analyze models/robots --q 0"}) {
    const CliRun r = run_bondc(cmd);
    EXPECT_EQ(r.status, 1) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("models/robots"), std::string::npos) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find("it is a directory, not a file"), std::string::npos) << cmd << "\n" << r.out;
    EXPECT_EQ(r.out.find("malformed XML"), std::string::npos) << cmd << "\n" << r.out;
  }
}

TEST(Cli, IndefiniteLinkInertiaIsAnError) {
  // ixx = iyy = izz = 1, ixy = -5: the diagonal alone looks positive.
  const CliRun passivity = run_bondc("passivity tests/data/urdf/indefinite_arm.bg");
  EXPECT_EQ(passivity.status, 1) << passivity.out;
  EXPECT_EQ(passivity.out.find("passive"), std::string::npos) << passivity.out;
  EXPECT_NE(passivity.out.find("link 'arm' has an inertia that is not positive semi-definite"), std::string::npos)
      << passivity.out;
  const CliRun analyze = run_bondc("analyze tests/data/urdf/indefinite_inertia.urdf --q 0");
  EXPECT_EQ(analyze.status, 1) << analyze.out;
  EXPECT_NE(analyze.out.find("tests/data/urdf/indefinite_inertia.urdf:8:5: error: link 'arm' has an inertia that "
                             "is not positive semi-definite: its principal moments are -4, 1 and 6 kg m^2"),
            std::string::npos)
      << analyze.out;
  EXPECT_EQ(analyze.out.find("moves no mass"), std::string::npos) << analyze.out;
}

TEST(Cli, AnalyzeNamesTheRealCause) {
  // A joint that moves nothing (a valid, massless link) and a URDF that is
  // no tree (the loop's link used to be counted twice).
  const std::pair<const char*, const char*> cases[] = {
      {"analyze tests/data/urdf/massless_arm.urdf --q 0",
       "the mass matrix of robot 'massless_arm' is not positive definite here: joint 'j1' moves no mass and no "
       "rotational inertia"},
      {"analyze tests/data/urdf/two_parents.urdf --q 0,0,0,0",
       "tests/data/urdf/two_parents.urdf:24:27: error: link 'tip' is the child of two joints, 'left_tip' (line 20) "
       "and 'right_tip'"}};
  for (const auto& [cmd, message] : cases) {
    const CliRun r = run_bondc(cmd);
    EXPECT_EQ(r.status, 1) << cmd << "\n" << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << cmd << "\n" << r.out;
  }
}
