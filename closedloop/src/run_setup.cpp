#include "bondc/closedloop/run_setup.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ostream>
#include <sstream>

#include "bondc/closedloop/cvode_plant.h"
#include "bondc/closedloop/environment.h"
#include "bondc/closedloop/report.h"
#include "bondc/closedloop/scenario_loader.h"
#include "bondc/closedloop/simbody_loop_plant.h"
#include "support/spelling.h"

namespace bondc::closedloop {

namespace {

using validation::SimbodyPlant;

// The per-joint values of the scenario at the robot's joint count.
bool joint_vector(const std::optional<JointValues>& v, int dof, const std::string& key,
                  DiagnosticEngine& diags, Eigen::VectorXd& out) {
  if (!v) return true;
  if (v->expand(dof, out)) return true;
  diags.error("scenario-dimension", v->where,
              "'" + key + "' has " + std::to_string(v->values.size()) + " values; the robot has " +
                  std::to_string(dof) + " joints")
      .note("give one number for every joint or one per joint");
  return false;
}

// Every link the environment names is one of the robot's.
bool check_links(const Scenario& s, const std::vector<std::string>& links, DiagnosticEngine& diags) {
  std::vector<const Located<std::string>*> named;
  for (const auto& w : s.wrenches) named.push_back(&w.link);
  for (const auto& p : s.planes) named.push_back(&p.link);
  for (const auto& d : s.devices) named.push_back(&d.link);
  for (const auto& p : s.payloads) named.push_back(&p.link);
  for (const auto& p : s.params)
    if (p.start) named.push_back(&p.start->link);
  bool ok = true;
  for (const auto* link : named) {
    if (link->value.empty() || std::find(links.begin(), links.end(), link->value) != links.end()) continue;
    auto b = diags.error("scenario-unknown-link", link->where, "the robot has no link '" + link->value + "'");
    if (auto near = closest_spelling(link->value, links)) b.note("did you mean '" + *near + "'?");
    ok = false;
  }
  return ok;
}

// Checks the scenario against the controller model before any C++ is
// compiled: joint counts, links, criteria columns.
bool check_scenario(const Scenario& s, const ControllerModel& m, DiagnosticEngine& diags, PreparedRun& run,
                    Eigen::VectorXd& armature) {
  const int n = m.dof;
  Eigen::VectorXd ignored;
  // Every check runs, so that the file's problems are reported together.
  bool ok = joint_vector(s.q0, n, "q0", diags, run.q0);
  ok = joint_vector(s.qd0, n, "qd0", diags, run.qd0) && ok;
  ok = joint_vector(s.armature, n, "armature", diags, armature) && ok;
  ok = joint_vector(s.viscous_friction, n, "viscous_friction", diags, ignored) && ok;
  ok = joint_vector(s.coulomb_friction, n, "coulomb_friction", diags, ignored) && ok;
  if (s.collision_stop) ok = joint_vector(s.collision_stop->brake_torque, n, "brake_torque", diags, ignored) && ok;
  ok = check_links(s, m.links, diags) && ok;
  return check_criterion_columns(s, loop_columns(n, m.telemetry, s.collision_stop.has_value()), diags) && ok;
}

// The plant's joints are the controller's, in the same order.
bool check_joints(const Scenario& s, const SimbodyPlant& plant, const bondc_controller_abi& abi,
                  DiagnosticEngine& diags) {
  const SourceRange where = s.urdf ? s.urdf->where : s.controller.where;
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

// What the plant's kinematics at q0 gives the scenario: the parameters
// written as a link's coordinate, the devices' surfaces written as offsets.
// False (with the error) for a link the URDF lacks.
bool resolve_start(PreparedRun& run, std::string& error) {
  spatial::SE3 pose;
  for (const auto& [index, start] : run.model.start_params) {
    if (!run.robot->frame_pose(run.q0, validation::FrameSpec{start.link.value, {}}, pose)) {
      error = "the plant's URDF has no link '" + start.link.value + "'";
      return false;
    }
    run.model.params[index] = pose.p[start.axis];
  }
  for (Device& d : run.scenario.devices) {
    if (!d.surface_offset) continue;
    const spatial::SE3 at{Eigen::Matrix3d::Identity(), d.point};
    if (!run.robot->frame_pose(run.q0, validation::FrameSpec{d.link.value, at}, pose)) {
      error = "the plant's URDF has no link '" + d.link.value + "'";
      return false;
    }
    d.params.surface_point = pose.p + *d.surface_offset;
  }
  return true;
}

// The collision stop at the robot's joint count, the brakes' torque the
// drives' limits unless the file gives it.
std::optional<CollisionStop> collision_stop(const Scenario& s, const bondc_controller_abi& abi) {
  if (!s.collision_stop) return std::nullopt;
  const CollisionStopSpec& spec = *s.collision_stop;
  CollisionStop stop{spec.observer_gain, spec.threshold, {}, spec.slip_velocity};
  if (!spec.brakes) return stop;
  stop.brake_torque = Eigen::Map<const Eigen::VectorXd>(abi.torque_limits, abi.dof);
  if (spec.brake_torque) spec.brake_torque->expand(abi.dof, stop.brake_torque);
  return stop;
}

// What a controller is made from: two runs with equal keys share it.
std::string controller_key(const Scenario& s) {
  std::ostringstream key;
  key.precision(17);
  key << s.controller.value.string() << '\n' << s.top;
  for (const Scenario::Param& p : s.params) key << '\n' << p.name.value << '=' << p.value << (p.unit ? p.unit->str() : "");
  return key.str();
}

// The robot's bond graph on CVODE (the scenario loader has refused what
// it cannot model): its viscous friction the scenario's, the integrator's
// tolerance its accuracy. False after printing the error.
bool make_cvode_plant(PreparedRun& run, const std::string& urdf, bool no_cache, std::ostream& err) {
  const Scenario& s = run.scenario;
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(urdf, ec);
  const PlantModelSpec spec{ec ? std::filesystem::absolute(urdf) : canonical, s.gravity, s.urdf_damping};
  std::string error;
  std::optional<PlantModel> model = load_plant_model(
      spec, no_cache,
      [&] { err << "run: compiling the CVODE plant (once; later runs reuse it from the cache)\n" << std::flush; },
      error);
  if (!model) {
    err << "bondc run: error: " << error << "\n";
    return false;
  }
  run.plant_compiled = model->compiled;
  Eigen::VectorXd friction = Eigen::VectorXd::Zero(run.robot->dof());
  if (s.viscous_friction) s.viscous_friction->expand(run.robot->dof(), friction);
  run.plant = CvodePlant::create(std::move(*model), friction, s.accuracy, error);
  if (!run.plant) {
    err << "bondc run: error: " << error << "\n";
    return false;
  }
  return true;
}

std::optional<PreparedRun> prepare_one(const Scenario& scenario, const RunOverrides& overrides,
                                       DiagnosticEngine& diags, std::ostream& err, ControllerMemo* memo) {
  PreparedRun run;
  Scenario& s = run.scenario = scenario;

  // The controller model, checked against the scenario, then compiled
  // (or found in the cache or the registry, or among those this process
  // loaded).
  const std::string memo_key = controller_key(s);
  const auto hit = memo ? memo->find(memo_key) : ControllerMemo::iterator{};
  if (memo && hit != memo->end()) {
    run.model = hit->second.first;
    run.controller = hit->second.second;
  } else {
    Compilation compilation;
    std::optional<ControllerModel> model = prepare_controller(s, compilation, diags, overrides.registry);
    compilation.diags.print(err);
    if (!model) {
      diags.print(err);
      return std::nullopt;
    }
    run.model = std::move(*model);
  }
  Eigen::VectorXd armature;
  if (!check_scenario(s, run.model, diags, run, armature)) {
    diags.print(err);
    return std::nullopt;
  }
  std::string error;
  if (run.controller.abi == nullptr) {
    std::optional<ControllerLibrary> controller = load_controller(
        run.model, overrides.no_cache,
        [&] {
          run.compiled = true;
          err << "run: compiling the controller (once; later runs reuse it from the cache)\n" << std::flush;
        },
        error);
    if (!controller) {
      err << "bondc run: error: " << error << "\n";
      return std::nullopt;
    }
    run.controller = std::move(*controller);
    if (memo) (*memo)[memo_key] = {run.model, run.controller};
  }
  const bondc_controller_abi& abi = *run.controller.abi;
  const int n = abi.dof;
  if (run.q0.size() == 0) run.q0 = Eigen::Map<const Eigen::VectorXd>(abi.q0, n);
  if (run.qd0.size() == 0) run.qd0 = Eigen::VectorXd::Zero(n);

  // The robot alone, then the plant with the joint physics and environment.
  const std::string urdf = (s.urdf ? s.urdf->value : run.model.urdf).string();
  validation::PlantOptions robot_options;
  robot_options.gravity = s.gravity;
  run.robot = SimbodyPlant::create(urdf, robot_options, error);
  if (!run.robot) {
    err << error << "\n";
    return std::nullopt;
  }
  if (!check_joints(s, *run.robot, abi, diags)) {
    diags.print(err);
    return std::nullopt;
  }
  if (!resolve_start(run, error)) {
    err << s.file.string() << ": error: " << error << "\n";
    return std::nullopt;
  }
  LoopSetup& setup = run.setup;
  setup.period = s.period;
  setup.duration = s.duration;
  setup.noise_q = s.noise_q;
  setup.noise_qd = s.noise_qd;
  setup.noise_seed = s.noise_seed;
  setup.collision_stop = collision_stop(s, abi);
  setup.armature = armature;
  if (s.torque_limits) setup.torque_limits = Eigen::Map<const Eigen::VectorXd>(abi.torque_limits, n);
  if (s.engine.value == PlantEngine::kCvode) {
    if (!make_cvode_plant(run, urdf, overrides.no_cache, err)) return std::nullopt;
    return run;
  }
  setup.environment = make_environment(s, run.robot, n, Eigen::Map<const Eigen::VectorXd>(abi.lower_limits, n),
                                       Eigen::Map<const Eigen::VectorXd>(abi.upper_limits, n));
  validation::PlantOptions options;
  options.gravity = s.gravity;
  options.joint_damping = s.urdf_damping;
  options.integrator_accuracy = s.accuracy;
  options.reflected_inertia = armature;
  for (const auto& p : s.payloads) options.payloads.push_back({p.link.value, p.mass, p.com, p.inertia});
  for (const auto& e : setup.environment) options.external_forces.push_back(e);
  run.simbody = SimbodyPlant::create(urdf, options, error);
  if (!run.simbody) {
    err << error << "\n";
    return std::nullopt;
  }
  run.plant = std::make_unique<SimbodyLoopPlant>(*run.simbody);
  return run;
}

}  // namespace

std::optional<std::vector<PreparedRun>> prepare_runs(const std::string& path, const RunOverrides& overrides,
                                                     std::ostream& err, const std::function<void(Scenario&)>& edit,
                                                     const ScenarioVariation* variation) {
  SourceManager own_sources;
  SourceManager& sources = variation && variation->sources ? *variation->sources : own_sources;
  DiagnosticEngine diags(sources);
  std::optional<Scenario> loaded =
      load_scenario(path, sources, diags, variation ? variation->patches : std::vector<ScenarioPatch>{});
  if (!loaded) {
    diags.print(err);
    return std::nullopt;
  }
  Scenario& file = *loaded;
  // An experiment's runs write to DIR/<run>; a single run to DIR.
  const bool experiment = !file.runs.empty();
  if (!experiment) file.runs.push_back(file);
  std::vector<PreparedRun> runs;
  for (Scenario& s : file.runs) {
    if (!overrides.out_dir.empty())
      s.out_dir = experiment ? std::filesystem::path(overrides.out_dir) / s.name : std::filesystem::path(overrides.out_dir);
    if (overrides.duration > 0.0) s.duration = overrides.duration;
    if (overrides.no_plots) s.plots = false;
    if (edit) edit(s);
    std::optional<PreparedRun> run = prepare_one(s, overrides, diags, err, variation ? variation->controllers : nullptr);
    if (!run) return std::nullopt;
    runs.push_back(std::move(*run));
  }
  return runs;
}

std::optional<PreparedRun> prepare_run(const std::string& path, const RunOverrides& overrides, std::ostream& err,
                                       const ScenarioVariation* variation) {
  std::optional<std::vector<PreparedRun>> runs = prepare_runs(path, overrides, err, {}, variation);
  if (!runs) return std::nullopt;
  if (runs->size() != 1) {
    err << path << ": error: the file has " << runs->size() << " runs ([[run]]), not one\n";
    return std::nullopt;
  }
  return std::move(runs->front());
}

LoopResult execute(PreparedRun& run) {
  const bondc_controller_abi& abi = *run.controller.abi;
  run.plant->reset(run.q0, run.qd0, 0.0);
  void* instance = abi.create(run.model.params.data());
  if (instance == nullptr) {
    LoopResult out;
    out.error = "cannot create the controller (out of memory)";
    return out;
  }
  LoopResult result = run_loop(*run.plant, *run.robot, abi, instance, run.setup);
  abi.destroy(instance);
  return result;
}

int execute_and_report(PreparedRun& run, std::ostream& out, std::ostream& err) {
  const Scenario& s = run.scenario;
  const bondc_controller_abi& abi = *run.controller.abi;
  out << s.name << ": " << run.model.model << " (" << run.model.passivity << ") on " << abi.robot_name << ", "
      << abi.dof << " joints, " << s.duration << " s at " << s.period * 1e3 << " ms"
      << (run.compiled ? "" : " (controller from the cache)")
      << (s.engine.value == PlantEngine::kSimbody ? ""
          : run.plant_compiled                   ? ", the robot's bond graph on CVODE"
                                                 : ", the robot's bond graph on CVODE (plant from the cache)")
      << "\n"
      << std::flush;
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  bool progress_shown = false;
  run.setup.progress = [&](double t) {
    const auto now = std::chrono::steady_clock::now();
    if (now - start > std::chrono::seconds(2) && now - last > std::chrono::milliseconds(500)) {
      char line[96];
      std::snprintf(line, sizeof line, "\rrun: t = %.3f / %g s (%3.0f%%)", t, s.duration, 100.0 * t / s.duration);
      err << line << std::flush;
      last = now;
      progress_shown = true;
    }
  };
  const LoopResult result = execute(run);
  run.setup.progress = {};
  if (progress_shown) err << "\n";

  RunFacts facts;
  facts.controller = run.model.model;
  facts.robot = abi.robot_name;
  facts.dof = abi.dof;
  facts.passivity = run.model.passivity;
  facts.plant_error = result.error;
  facts.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  facts.simulated_seconds = result.table.rows.empty() ? 0.0 : result.table.rows.back().front();
  const std::vector<CriterionResult> results = evaluate_criteria(s, result.table);
  std::string warning;
  if (std::string e = write_run(s, facts, result.table, results, warning); !e.empty()) {
    err << e << "\n";
    return 1;
  }
  if (!warning.empty()) err << "bondc run: warning: no plots: " << warning << "\n";
  char line[256];
  std::snprintf(line, sizeof line, "simulated %g s in %.2f s wall (real-time factor %.1f); wrote %s/run.csv, summary.md%s\n",
                facts.simulated_seconds, facts.wall_seconds, facts.simulated_seconds / facts.wall_seconds,
                s.out_dir.string().c_str(), s.plots && warning.empty() ? " and plots" : "");
  out << line;
  bool pass = result.error.empty();
  if (!result.error.empty()) err << "bondc run: error: " << result.error << "\n";
  for (const CriterionResult& r : results) {
    out << "  " << (r.pass ? "pass " : "FAIL ") << r.text << ": " << experiments::format_number(r.value) << "\n";
    pass = pass && r.pass;
  }
  return pass ? 0 : 1;
}

}  // namespace bondc::closedloop
