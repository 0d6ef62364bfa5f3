// bondc-run (`bondc run SCENARIO`): a controller model in closed loop on the
// Simbody plant of its URDF, as a scenario file says (closedloop/).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bondc/closedloop/controller_library.h"
#include "bondc/closedloop/engine.h"
#include "bondc/closedloop/environment.h"
#include "bondc/closedloop/report.h"
#include "bondc/closedloop/scenario_loader.h"
#include "bondc/robot/robot_model.h"
#include "support/spelling.h"

namespace {

namespace cl = bondc::closedloop;
namespace fs = std::filesystem;
using bondc::validation::SimbodyPlant;

constexpr int kOk = 0, kFailed = 1, kUsage = 2;

const char* const kHelp =
    "usage: bondc run SCENARIO.toml [--out DIR] [--duration S] [--no-cache] [--no-plots]\n"
    "\n"
    "Runs the scenario's controller model in closed loop on the Simbody plant\n"
    "of the model's URDF: compiles the controller (cached per user, like bondc\n"
    "simulate), samples it every period with zero-order hold, applies the\n"
    "scenario's environment (wrenches, planes, the chapter-4 device, payloads,\n"
    "joint friction and stops), and writes DIR/run.csv, DIR/summary.md and the\n"
    "plots (python3-matplotlib). The scenario's keys: docs/scenarios.md.\n"
    "\n"
    "  --out DIR      output folder (default: the scenario's [output] dir, else\n"
    "                 its name, in the current directory)\n"
    "  --duration S   simulated time instead of the scenario's\n"
    "  --no-cache     compile the controller anew\n"
    "  --no-plots     write no plots\n"
    "\n"
    "exit status: 0 every criterion holds, 1 a criterion failed, the run\n"
    "stopped early or the input has errors, 2 wrong usage\n";

int usage(const std::string& message) {
  std::cerr << "bondc run: error: " << message << "\nrun 'bondc run --help' for usage\n";
  return kUsage;
}

struct Args {
  std::string scenario, out;
  double duration = -1.0;
  bool no_cache = false, no_plots = false;
};

int parse(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "-h" || s == "--help") {
      std::cout << kHelp;
      std::exit(kOk);
    } else if (s == "--out" || s == "--duration") {
      if (i + 1 == argc) return usage(s + " takes a value");
      const std::string v = argv[++i];
      if (s == "--out") {
        a.out = v;
        continue;
      }
      char* end = nullptr;
      a.duration = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !std::isfinite(a.duration) || !(a.duration > 0.0))
        return usage("--duration takes a positive number of seconds");
    } else if (s == "--no-cache") {
      a.no_cache = true;
    } else if (s == "--no-plots") {
      a.no_plots = true;
    } else if (!s.empty() && s[0] == '-') {
      return usage("unknown option '" + s + "'");
    } else if (a.scenario.empty()) {
      a.scenario = s;
    } else {
      return usage("expected one scenario file");
    }
  }
  return a.scenario.empty() ? usage("no scenario file") : kOk;
}

// The per-joint values of the scenario at the robot's joint count.
bool joint_vector(const std::optional<cl::JointValues>& v, int dof, const std::string& key,
                  bondc::DiagnosticEngine& diags, Eigen::VectorXd& out) {
  if (!v) return true;
  if (v->expand(dof, out)) return true;
  diags.error("scenario-dimension", v->where,
              "'" + key + "' has " + std::to_string(v->values.size()) + " values; the robot has " +
                  std::to_string(dof) + " joints")
      .note("give one number for every joint or one per joint");
  return false;
}

// Every link the environment names is one of the robot's.
bool check_links(const cl::Scenario& s, const std::vector<std::string>& links, bondc::DiagnosticEngine& diags) {
  std::vector<const cl::Located<std::string>*> named;
  for (const auto& w : s.wrenches) named.push_back(&w.link);
  for (const auto& p : s.planes) named.push_back(&p.link);
  for (const auto& d : s.devices) named.push_back(&d.link);
  for (const auto& p : s.payloads) named.push_back(&p.link);
  bool ok = true;
  for (const auto* link : named) {
    if (link->value.empty() || std::find(links.begin(), links.end(), link->value) != links.end()) continue;
    auto b = diags.error("scenario-unknown-link", link->where, "the robot has no link '" + link->value + "'");
    if (auto near = bondc::closest_spelling(link->value, links)) b.note("did you mean '" + *near + "'?");
    ok = false;
  }
  return ok;
}

// The scenario's per-joint values at the robot's joint count.
struct JointSetup {
  Eigen::VectorXd q0, qd0, armature;
};

// Checks the scenario against the controller model before any C++ is
// compiled: joint counts, links, criteria columns.
bool check_scenario(const cl::Scenario& s, const cl::ControllerModel& m, bondc::DiagnosticEngine& diags,
                    JointSetup& j) {
  const int n = m.dof;
  Eigen::VectorXd ignored;
  bool ok = joint_vector(s.q0, n, "q0", diags, j.q0) & joint_vector(s.qd0, n, "qd0", diags, j.qd0) &
            joint_vector(s.armature, n, "armature", diags, j.armature) &
            joint_vector(s.viscous_friction, n, "viscous_friction", diags, ignored) &
            joint_vector(s.coulomb_friction, n, "coulomb_friction", diags, ignored);
  ok = check_links(s, m.links, diags) && ok;
  return cl::check_criterion_columns(s, cl::loop_columns(n, m.telemetry), diags) && ok;
}

// The plant's joints are the controller's, in the same order.
bool check_joints(const cl::Scenario& s, const SimbodyPlant& plant, const bondc_controller_abi& abi,
                  bondc::DiagnosticEngine& diags) {
  const bondc::SourceRange where = s.urdf ? s.urdf->where : s.controller.where;
  if (plant.dof() != abi.dof) {
    diags.error("scenario-dimension", where,
                "the plant's URDF has " + std::to_string(plant.dof()) + " joints; the controller has " +
                    std::to_string(abi.dof));
    return false;
  }
  for (int i = 0; i < abi.dof; ++i)
    if (plant.joint_names()[std::size_t(i)] != abi.joint_names[i]) {
      diags.error("scenario-dimension", where,
                  "joint " + std::to_string(i + 1) + " of the plant is '" + plant.joint_names()[std::size_t(i)] +
                      "', the controller's is '" + abi.joint_names[i] + "'");
      return false;
    }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (int rc = parse(argc, argv, args)) return rc;
  bondc::SourceManager sources;
  bondc::DiagnosticEngine diags(sources);
  std::optional<cl::Scenario> loaded = cl::load_scenario(args.scenario, sources, diags);
  if (!loaded) {
    diags.print(std::cerr);
    return kFailed;
  }
  cl::Scenario& s = *loaded;
  if (!args.out.empty()) s.out_dir = args.out;
  if (args.duration > 0.0) s.duration = args.duration;
  if (args.no_plots) s.plots = false;

  // The controller model, checked against the scenario, then compiled
  // (or found in the cache).
  bondc::Compilation compilation;
  std::optional<cl::ControllerModel> model = cl::prepare_controller(s, compilation, diags);
  compilation.diags.print(std::cerr);
  JointSetup joints;
  if (!model || !check_scenario(s, *model, diags, joints)) {
    diags.print(std::cerr);
    return kFailed;
  }
  std::string error;
  bool compiled = false;
  std::optional<cl::ControllerLibrary> controller = cl::load_controller(
      *model, args.no_cache,
      [&] {
        compiled = true;
        std::cerr << "run: compiling the controller (once; later runs reuse it from the cache)\n";
      },
      error);
  if (!controller) {
    std::cerr << "bondc run: error: " << error << "\n";
    return kFailed;
  }
  const bondc_controller_abi& abi = *controller->abi;
  const int n = abi.dof;
  if (joints.q0.size() == 0) joints.q0 = Eigen::Map<const Eigen::VectorXd>(abi.q0, n);
  if (joints.qd0.size() == 0) joints.qd0 = Eigen::VectorXd::Zero(n);

  // The plant, and a plant of the robot alone: the gravity the controller
  // compensates, and kinematics for the environment.
  const fs::path urdf = s.urdf ? s.urdf->value : model->urdf;
  bondc::validation::PlantOptions robot_options;
  robot_options.gravity = s.gravity;
  std::shared_ptr<const SimbodyPlant> robot = SimbodyPlant::create(urdf.string(), robot_options, error);
  if (!robot) {
    std::cerr << error << "\n";
    return kFailed;
  }
  if (!check_joints(s, *robot, abi, diags)) {
    diags.print(std::cerr);
    return kFailed;
  }

  cl::LoopSetup setup;
  setup.period = s.period;
  setup.duration = s.duration;
  setup.noise_q = s.noise_q;
  setup.noise_qd = s.noise_qd;
  setup.noise_seed = s.noise_seed;
  if (s.torque_limits) setup.torque_limits = Eigen::Map<const Eigen::VectorXd>(abi.torque_limits, n);
  setup.environment = cl::make_environment(s, robot, n, Eigen::Map<const Eigen::VectorXd>(abi.lower_limits, n),
                                           Eigen::Map<const Eigen::VectorXd>(abi.upper_limits, n));
  bondc::validation::PlantOptions options;
  options.gravity = s.gravity;
  options.joint_damping = s.urdf_damping;
  options.integrator_accuracy = s.accuracy;
  options.reflected_inertia = joints.armature;
  for (const auto& p : s.payloads) options.payloads.push_back({p.link.value, p.mass, p.com, p.inertia});
  for (const auto& e : setup.environment) options.external_forces.push_back(e);
  std::unique_ptr<SimbodyPlant> plant = SimbodyPlant::create(urdf.string(), options, error);
  if (!plant) {
    std::cerr << error << "\n";
    return kFailed;
  }
  plant->reset(joints.q0, joints.qd0);

  std::printf("%s: %s (%s) on %s, %d joints, %g s at %g ms%s\n", s.name.c_str(), model->model.c_str(),
              model->passivity.c_str(), abi.robot_name, n, s.duration, s.period * 1e3,
              compiled ? "" : " (controller from the cache)");
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  bool progress_shown = false;
  setup.progress = [&](double t) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start > std::chrono::seconds(2) && now - last > std::chrono::milliseconds(500)) {
      std::fprintf(stderr, "\rrun: t = %.3f / %g s (%3.0f%%)", t, s.duration, 100.0 * t / s.duration);
      last = now;
      progress_shown = true;
    }
  };
  void* instance = abi.create(model->params.data());
  if (instance == nullptr) {
    std::cerr << "bondc run: error: cannot create the controller\n";
    return kFailed;
  }
  cl::LoopResult result = cl::run_loop(*plant, *robot, abi, instance, setup);
  abi.destroy(instance);
  if (progress_shown) std::fprintf(stderr, "\n");

  cl::RunFacts facts;
  facts.controller = model->model;
  facts.robot = abi.robot_name;
  facts.dof = n;
  facts.passivity = model->passivity;
  facts.plant_error = result.error;
  facts.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  facts.simulated_seconds = result.table.rows.empty() ? 0.0 : result.table.rows.back().front();
  const std::vector<cl::CriterionResult> results = cl::evaluate_criteria(s, result.table);
  std::string warning;
  if (std::string err = cl::write_run(s, facts, result.table, results, warning); !err.empty()) {
    std::cerr << err << "\n";
    return kFailed;
  }
  if (!warning.empty()) std::cerr << "bondc run: warning: no plots: " << warning << "\n";
  std::printf("simulated %g s in %.2f s wall (real-time factor %.1f); wrote %s/run.csv, summary.md%s\n",
              facts.simulated_seconds, facts.wall_seconds, facts.simulated_seconds / facts.wall_seconds,
              s.out_dir.string().c_str(), s.plots && warning.empty() ? " and plots" : "");
  bool pass = result.error.empty();
  if (!result.error.empty()) std::cerr << "bondc run: error: " << result.error << "\n";
  for (const cl::CriterionResult& r : results) {
    std::printf("  %s %s: %s\n", r.pass ? "pass" : "FAIL", r.text.c_str(),
                bondc::experiments::format_number(r.value).c_str());
    pass = pass && r.pass;
  }
  return pass ? kOk : kFailed;
}
