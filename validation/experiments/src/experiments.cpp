#include "bondc/experiments/experiments.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

#include "bondc/control/trajectory_circle.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/collision_device.h"
#include "bondc/experiments/iiwa14_model.h"
#include "bondc/experiments/loop.h"
#include "bondc/experiments/metrics.h"
#include "bondc/experiments/superposition_standin.h"
#include "bondc/experiments/trajectory_start.h"
#include "ch3_circle_nullspace.h"
#include "ch3_circle_nullspace_decoupled.h"
#include "ch3_circle_shaping.h"
#include "ch3_circle_shaping_unchecked.h"
#include "ch3_circle_superposition.h"
#include "ch3_line_nullspace.h"
#include "ch3_line_nullspace_decoupled.h"
#include "ch3_line_shaping.h"
#include "ch3_line_superposition.h"
#include "ch4_energy_budget.h"
#include "support/plot_script.h"

namespace bondc::experiments {

namespace {

using Robot = Iiwa14Model;
using Vector = Robot::Vector;
namespace iiwa = robots::iiwa14;

Vector degrees(std::initializer_list<double> values) {
  Vector q;
  int i = 0;
  for (const double v : values) {
    q[i++] = v * std::numbers::pi / 180.0;
  }
  return q;
}

// Initial configurations of tables F.1 and F.2.
Vector table_f1_configuration() { return degrees({-15.80, 30.00, 24.23, -90.49, 6.48, -60.00, 36.48}); }
Vector table_f2_configuration() { return degrees({-15.64, 53.09, 24.23, -88.97, -10.21, -69.24, 43.93}); }

constexpr const char* kStandinLabel = "superposition (hand-written stand-in)";
constexpr const char* kSuperpositionLine =
    "superposition (generated from models/bondgraphs/controllers/ch3_line_superposition.bg)";
constexpr const char* kSuperpositionCircle =
    "superposition (generated from models/bondgraphs/controllers/ch3_circle_superposition.bg)";
constexpr const char* kNullspaceLine =
    "nullspace projection (generated from models/bondgraphs/controllers/ch3_line_nullspace.bg)";
constexpr const char* kNullspaceCircle =
    "nullspace projection (generated from models/bondgraphs/controllers/ch3_circle_nullspace.bg)";
constexpr const char* kDecoupledLine =
    "nullspace projection, decoupled (generated from models/bondgraphs/controllers/ch3_line_nullspace_decoupled.bg)";
constexpr const char* kDecoupledCircle =
    "nullspace projection, decoupled (generated from models/bondgraphs/controllers/"
    "ch3_circle_nullspace_decoupled.bg)";
constexpr const char* kShapingLine =
    "impedance shaping (generated from models/bondgraphs/controllers/ch3_line_shaping.bg)";
constexpr const char* kShapingCircle =
    "impedance shaping (generated from models/bondgraphs/controllers/ch3_circle_shaping.bg)";
constexpr const char* kShapingUncheckedCircle =
    "impedance shaping without the passivity check (generated from "
    "models/bondgraphs/controllers/ch3_circle_shaping_unchecked.bg)";
constexpr const char* kEnergyBudget =
    "energy budget (generated from models/bondgraphs/controllers/ch4_energy_budget.bg)";
// L_max of sec. 4.3.4 (the hand's transient threshold, table 4.2), J.
constexpr double kLMax = 0.52;

// Every caller passes a literal format; the helper only forwards it.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
std::string fmt(const char* format, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}
#pragma GCC diagnostic pop

std::unique_ptr<validation::SimbodyPlant> make_plant(
    const ExperimentOptions& options,
    std::vector<std::shared_ptr<const validation::ExternalForceElement>> externals,
    std::string& error) {
  validation::PlantOptions plant_options;
  plant_options.external_forces = std::move(externals);
  if (options.rotors) {
    plant_options.reflected_inertia =
        Eigen::Map<const Eigen::VectorXd>(kAssumedReflectedInertia.data(), Robot::kDof);
  }
  return validation::SimbodyPlant::create(options.urdf, plant_options, error);
}

std::function<void(double)> progress_for(const ExperimentOptions& options,
                                         const std::string& what, double duration) {
  if (!options.progress) {
    return {};
  }
  return [&options, what, duration](double t) {
    options.progress(what + ": " + fmt("%.1f", t) + " / " + fmt("%.1f", duration) + " s");
  };
}

template <class Controller>
ControllerRun timed_run(validation::SimbodyPlant& plant, Controller& controller,
                        const LoopOptions& loop, bool rotors, std::string name,
                        std::string label) {
  ControllerRun run;
  run.name = std::move(name);
  run.label = std::move(label);
  const auto start = std::chrono::steady_clock::now();
  // The observer (the robot's own model) knows the rotors when the plant
  // has them.
  run.table = rotors ? run_loop<Iiwa14RotorModel>(plant, controller, loop)
                     : run_loop<Robot>(plant, controller, loop);
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

double column_min(const Table& t, const char* name) {
  const std::vector<double> c = t.column(name);
  return c.empty() ? 0.0 : *std::min_element(c.begin(), c.end());
}

double column_max_abs(const Table& t, const char* name) {
  double m = 0.0;
  for (const double v : t.column(name)) {
    m = std::max(m, std::fabs(v));
  }
  return m;
}

// A task's error column: the first of `columns` the run logged (the
// controllers name their springs differently: the orientation is the
// flange spring's rotation in superposition, its own spring under
// nullspace projection).
struct TaskColumn {
  std::vector<const char*> columns;
  const char* title;
};

std::vector<double> task_errors(const Table& t, const TaskColumn& task) {
  for (const char* c : task.columns)
    if (t.index(c) >= 0) return t.column(c);
  return {};
}

// The RMSE table of the chapter-3 experiments (eq. 3.53), one row per run.
void rmse_tables(ExperimentResult& r, const std::vector<TaskColumn>& tasks) {
  std::ostringstream md;
  std::ostringstream console;
  md << "| controller |";
  console << "RMSE (eq. 3.53)";
  for (const TaskColumn& task : tasks) {
    md << " RMSE " << task.title << " |";
    console << " | " << task.title;
  }
  md << " min controller balance (J) | max abs plant balance (J) |\n| --- |";
  console << "\n";
  for (std::size_t i = 0; i < tasks.size() + 2; ++i) {
    md << " ---: |";
  }
  md << "\n";
  for (const ControllerRun& run : r.runs) {
    md << "| " << run.label << " |";
    console << "  " << run.label;
    for (const TaskColumn& task : tasks) {
      const double value = rmse(task_errors(run.table, task));
      const bool angle = std::string(task.columns.front()).find("rotation") != std::string::npos;
      const std::string text = angle ? fmt("%.4f rad", value) : fmt("%.2f mm", 1e3 * value);
      md << " " << text << " |";
      console << " | " << text;
    }
    md << " " << fmt("%.3e", column_min(run.table, "controller_balance")) << " | "
       << fmt("%.3e", column_max_abs(run.table, "plant_balance")) << " |\n";
    console << "\n";
  }
  r.summary += md.str();
  r.console += console.str();
}

// Runs `controller` from rest at q0 on a fresh plant with `externals`;
// false (and r.error set) when the plant cannot be built.
template <class Controller>
bool run_controller(ExperimentResult& r, const ExperimentOptions& options, const Vector& q0, Controller& controller,
                    LoopOptions loop, std::vector<std::shared_ptr<const validation::ExternalForceElement>> externals,
                    const std::string& name, const std::string& label) {
  std::string error;
  const auto plant = make_plant(options, std::move(externals), error);
  if (!plant) {
    r.error = error;
    return false;
  }
  plant->reset(Eigen::VectorXd(q0), Eigen::VectorXd::Zero(Robot::kDof));
  loop.duration = r.duration;
  loop.progress = progress_for(options, r.name + ": " + name, r.duration);
  r.runs.push_back(timed_run(*plant, controller, loop, options.rotors, name, label));
  return true;
}

ExperimentResult ch3_line(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "ch3-line";
  const control::LineTrajectory probe = control::LineTrajectory::experiment1(
      Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  r.duration = options.duration > 0.0 ? options.duration : probe.duration() + 1.0;
  const Vector q0 = table_f1_configuration();
  const spatial::SE3 X0 = Robot::flange_pose(q0);
  auto superposition = starting_at<controllers::Ch3LineSuperposition>(q0);
  if (!run_controller(r, options, q0, superposition, {}, {}, "superposition", kSuperpositionLine)) return r;
  auto nullspace = starting_at<controllers::Ch3LineNullspace>(q0);
  if (!run_controller(r, options, q0, nullspace, {}, {}, "nullspace_projection", kNullspaceLine)) return r;
  auto shaping = starting_at<controllers::Ch3LineShaping>(q0);
  if (!run_controller(r, options, q0, shaping, {}, {}, "impedance_shaping", kShapingLine)) return r;
  auto decoupled = starting_at<controllers::Ch3LineNullspaceDecoupled>(q0);
  if (!run_controller(r, options, q0, decoupled, {}, {}, "nullspace_projection_decoupled", kDecoupledLine)) return r;

  std::ostringstream md;
  md << "# ch3-line: end-effector on a line, elbow held (sec. 3.5.1)\n\n"
     << "Initial configuration and gains of table F.1; the flange moves "
     << "0.15 m along world x and back, 3 s per stroke, three times (table G.2's "
     << "cosine profile), then holds; the elbow point (origin of iiwa_link_4) is held. "
     << "5 ms control period, zero-order hold. Simulated " << fmt("%.3f", r.duration)
     << " s.\n\nFlange start " << fmt("(%.4f", X0.p.x()) << fmt(", %.4f", X0.p.y())
     << fmt(", %.4f) m.", X0.p.z()) << "\n\n"
     << "Controllers: " << kSuperpositionLine << " (eq. 3.57); " << kNullspaceLine
     << " (eq. 3.58, plain task torques J^T F); " << kShapingLine
     << " (eq. 3.60, a = 0.3, m_rob = 26.334 kg, the hierarchical passivity check); " << kDecoupledLine
     << " (eq. 3.58 with the hats: task torques J^T Lambda F, task mass 1 kg).\n\n"
     << "The controller balance is the energy the controller received from the robot, -(tau - g)^T dq "
     << "summed over the cycles, plus what the trajectory supplied (telemetry reference_power, "
     << "trapezoidal rule), minus the change of its springs' energy: >= 0 for a passive controller.\n\n";
  r.summary = md.str();
  rmse_tables(r, {{{"tm_e_flange"}, "main task (flange)"}, {{"tm_e_elbow"}, "elbow"}});
  return r;
}

ExperimentResult ch3_circle(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "ch3-circle";
  const control::CircleTrajectory probe = control::CircleTrajectory::experiment2(
      Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity());
  r.duration = options.duration > 0.0 ? options.duration : probe.duration() + 1.0;
  const Vector q0 = table_f2_configuration();
  auto superposition = starting_at<controllers::Ch3CircleSuperposition>(q0);
  if (!run_controller(r, options, q0, superposition, {}, {}, "superposition", kSuperpositionCircle)) return r;
  auto nullspace = starting_at<controllers::Ch3CircleNullspace>(q0);
  if (!run_controller(r, options, q0, nullspace, {}, {}, "nullspace_projection", kNullspaceCircle)) return r;
  auto shaping = starting_at<controllers::Ch3CircleShaping>(q0);
  if (!run_controller(r, options, q0, shaping, {}, {}, "impedance_shaping", kShapingCircle)) return r;
  auto unchecked = starting_at<controllers::Ch3CircleShapingUnchecked>(q0);
  if (!run_controller(r, options, q0, unchecked, {}, {}, "impedance_shaping_unchecked", kShapingUncheckedCircle))
    return r;
  auto decoupled = starting_at<controllers::Ch3CircleNullspaceDecoupled>(q0);
  if (!run_controller(r, options, q0, decoupled, {}, {}, "nullspace_projection_decoupled", kDecoupledCircle))
    return r;

  std::ostringstream md;
  md << "# ch3-circle: circle, elbow and orientation held (sec. 3.5.2)\n\n"
     << "Initial configuration and gains of table F.2; the flange runs a circle of "
     << "0.07 m diameter in the horizontal plane (centre along -x of the start), 5 s per "
     << "turn at constant speed, four turns, then holds; the elbow point and the flange "
     << "orientation are held. 5 ms control period, zero-order hold. Simulated "
     << fmt("%.3f", r.duration) << " s.\n\n"
     << "Controllers: " << kSuperpositionCircle << " (eq. 3.62); " << kNullspaceCircle
     << " (eq. 3.63, the reduced gains of table F.2, plain task torques J^T F); " << kShapingCircle
     << " and " << kShapingUncheckedCircle << " (eq. 3.64, a = 0.3, b = 1400); " << kDecoupledCircle
     << " (eq. 3.63 with the hats: task torques J^T Lambda F, task mass 1 kg and inertia 1 kg m^2).\n\n"
     << "The controller balance is the energy the controller received from the robot, -(tau - g)^T dq "
     << "summed over the cycles, plus what the trajectory supplied (telemetry reference_power, "
     << "trapezoidal rule), minus the change of its springs' energy: >= 0 for a passive controller.\n\n";
  r.summary = md.str();
  rmse_tables(r, {{{"tm_e_flange"}, "main task (flange)"},
                  {{"tm_e_elbow"}, "elbow"},
                  {{"tm_e_flange_rotation", "tm_e_orientation_rotation"}, "orientation"}});
  return r;
}

// What ch4-collision reports of one run (NaN where it did not happen).
struct CollisionMetrics {
  double contact_time = std::nan("");
  double contact_speed = std::nan("");
  double peak_force = std::nan("");
  double quasi_static_force = std::nan("");
  double stop_time = std::nan("");
  double max_l_c = std::nan("");
};

CollisionMetrics collision_metrics(const Table& t) {
  CollisionMetrics m;
  const std::vector<double> time = t.column("t");
  const std::vector<double> force = t.column("device_force");
  const std::vector<double> stopped = t.column("stopped");
  const std::vector<double> l_c = t.column("tm_l_c");
  const auto contact = static_cast<std::size_t>(
      std::find_if(force.begin(), force.end(), [](double f) { return f > 0.0; }) - force.begin());
  const auto stop = static_cast<std::size_t>(std::find(stopped.begin(), stopped.end(), 1.0) - stopped.begin());
  if (contact < force.size()) {
    m.contact_time = time[contact];
    const Vector q = Eigen::Map<const Vector>(&t.rows[contact][1]);
    const Vector qd = Eigen::Map<const Vector>(&t.rows[contact][1 + Robot::kDof]);
    m.contact_speed = (Robot::flange_jacobian(q).topRows<3>() * qd).norm();
    m.peak_force = *std::max_element(force.begin() + static_cast<long>(contact), force.end());
    const std::size_t qs = first_sample_at(time, time[contact] + 0.5);
    if (qs < force.size()) m.quasi_static_force = force[qs];
  }
  if (stop < stopped.size()) m.stop_time = time[stop];
  // While the controller drives the robot (after a stop its torque is not applied).
  if (!l_c.empty()) m.max_l_c = *std::max_element(l_c.begin(), l_c.begin() + static_cast<long>(std::min(stop, l_c.size() - 1) + 1));
  return m;
}

ExperimentResult ch4_collision(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "ch4-collision";
  r.duration = options.duration > 0.0 ? options.duration : 3.5;
  const bool hand = options.device == "hand";
  if (!hand && options.device != "arm") {
    r.error = "unknown device '" + options.device + "' (arm or hand)";
    return r;
  }
  const Vector q0 = table_f1_configuration();
  const spatial::SE3 X0 = Robot::flange_pose(q0);
  // Transfer motion of table G.2: along -x, A_x = 0.7 m in t_x = 4 s
  // (cosine profile). The device's pad surface is met half-way, where the
  // desired speed peaks (pi A_x / (2 t_x) = 0.27 m/s).
  const Eigen::Vector3d direction = -Eigen::Vector3d::UnitX();
  const control::LineTrajectory transfer(X0.p, X0.R, direction, 0.7, 4.0, 1);
  CollisionDeviceParams device_params;
  device_params.spring_stiffness =
      hand ? CollisionDeviceParams::kHandSpring : CollisionDeviceParams::kArmSpring;
  device_params.normal = direction;
  device_params.surface_point = X0.p + 0.35 * direction;
  auto device = std::make_shared<CollisionDevice>(
      device_params, Robot::kFlangeLinkName, Eigen::Vector3d::Zero(),
      [](const Eigen::VectorXd& q) { return Robot::flange_pose(Vector(q)); });
  // Appendix G.2: K_p = 1500 N/m, K_eps = 150 N m/rad, zeta = 0.8,
  // beta_ns = 0.5; K_q = 0.
  const SuperpositionGains gains{.k_flange = 1500.0, .zeta_flange = 0.8, .k_rotation = 150.0,
                                 .zeta_rotation = 0.8, .beta = 0.5};
  LoopOptions loop;
  loop.device = device.get();
  loop.classical_stop = true;
  loop.stop.brake_torque = Eigen::Map<const Eigen::VectorXd>(iiwa::kEffortLimits.data(),
                                                              Robot::kDof);
  SuperpositionStandin<Robot, control::LineTrajectory> standin(gains, transfer, q0);
  if (!run_controller(r, options, q0, standin, loop, {device}, "classical_stop",
                      std::string("classical stop with brakes, ") + kStandinLabel)) {
    return r;
  }

  auto budget = starting_at<controllers::Ch4EnergyBudget>(q0);
  LoopOptions budget_loop;
  budget_loop.device = device.get();
  if (!run_controller(r, options, q0, budget, budget_loop, {device}, "energy_budget", kEnergyBudget)) return r;

  const double k_push = 1500.0;  // the controller's translational stiffness along the push, N/m
  const double bound = std::sqrt(2.0 * k_push * kLMax);
  std::ostringstream md;
  md << "# ch4-collision: the classical collision reaction against the energy budget (secs. 4.2.1, 4.3.4)\n\n"
     << "Initial configuration of table F.1, gains of appendix G.2; the flange moves along "
     << "-x (0.7 m in 4 s, table G.2's profile) towards the collision measurement device "
     << "(" << (hand ? "hand spring, 75 N/mm" : "arm spring, 25 N/mm")
     << ", in series with a 10 mm pad) whose surface is 0.35 m ahead. Classical reaction: stop when any "
     << "joint's external torque estimate (momentum observer, 100 1/s) exceeds 20 N m, "
     << "drives off, brakes on (holding torques = the joint torque limits), controller "
     << kStandinLabel << ". Energy budget: " << kEnergyBudget << ", L_max = 0.52 J, no stop. Simulated "
     << fmt("%.3f", r.duration) << " s.\n\n"
     << "The energy budget bounds the quasi-static force by sqrt(2 k L_max) = " << fmt("%.2f N", bound)
     << " for the controller stiffness k = 1500 N/m along the push.\n\n";
  std::ostringstream console;
  md << "| quantity | classical stop | energy budget |\n| --- | ---: | ---: |\n";
  const CollisionMetrics classical = collision_metrics(r.runs[0].table);
  const CollisionMetrics budgeted = collision_metrics(r.runs[1].table);
  auto row = [&](const char* what, double a, double b, const char* format) {
    md << "| " << what << " | " << (std::isfinite(a) ? fmt(format, a) : "-") << " | "
       << (std::isfinite(b) ? fmt(format, b) : "-") << " |\n";
  };
  row("first contact (s)", classical.contact_time, budgeted.contact_time, "%.3f");
  row("flange speed at contact v_col (m/s)", classical.contact_speed, budgeted.contact_speed, "%.3f");
  row("peak (transient) force (N)", classical.peak_force, budgeted.peak_force, "%.2f");
  row("quasi-static force, 0.5 s after first contact (N)", classical.quasi_static_force,
      budgeted.quasi_static_force, "%.2f");
  row("stop triggered (s)", classical.stop_time, budgeted.stop_time, "%.3f");
  row("max L_c while the controller drives (J)", classical.max_l_c, budgeted.max_l_c, "%.3f");
  md << "\nL_c is the controlled energy T + kappa U of eqs. (4.8), (4.10) (kappa = 1 for the classical "
     << "controller, which does not limit it), against L_max = " << fmt("%.2f J", kLMax) << ".\n";
  for (const auto& [name, m] : {std::pair{"classical stop", classical}, std::pair{"energy budget", budgeted}}) {
    console << name << ": peak force " << fmt("%.2f N", m.peak_force) << ", quasi-static force "
            << fmt("%.2f N", m.quasi_static_force) << ", max L_c " << fmt("%.3f J", m.max_l_c) << "\n";
  }
  r.summary = md.str();
  r.console = console.str();
  return r;
}

}  // namespace

std::vector<std::string> experiment_names() { return {"ch3-line", "ch3-circle", "ch4-collision"}; }

ExperimentResult run_experiment(const std::string& name, const ExperimentOptions& options) {
  if (name == "ch3-line") {
    return ch3_line(options);
  }
  if (name == "ch3-circle") {
    return ch3_circle(options);
  }
  if (name == "ch4-collision") {
    return ch4_collision(options);
  }
  ExperimentResult r;
  r.name = name;
  r.error = "unknown experiment '" + name + "' (ch3-line, ch3-circle or ch4-collision)";
  return r;
}

std::string write_experiment(const ExperimentResult& result, const ExperimentOptions& options,
                             std::string& warning) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) {
    return options.out_dir + ": error: cannot create the folder (" + ec.message() + ")";
  }
  const fs::path dir(options.out_dir);
  std::ofstream manifest(dir / "manifest.csv", std::ios::binary);
  manifest << "experiment,name,label,file\n";
  for (const ControllerRun& run : result.runs) {
    const std::string file = run.name + ".csv";
    if (std::string err = run.table.write_csv((dir / file).string()); !err.empty()) {
      return err;
    }
    // Labels may hold commas: quoted (they hold no quotes).
    manifest << result.name << ',' << run.name << ",\"" << run.label << "\"," << file << '\n';
  }
  manifest.close();
  std::ofstream summary(dir / "summary.md", std::ios::binary);
  summary << result.summary;
  summary.close();
  if (!manifest || !summary) {
    return options.out_dir + ": error: writing manifest.csv or summary.md failed";
  }
  if (!options.plots) {
    return {};
  }
  const PlotOutcome plot = run_plot_script("plot_experiment.py", "BONDC_PLOT_EXPERIMENT_SCRIPT", options.out_dir);
  if (plot.kind == PlotOutcome::Kind::kFailed) return plot.message;
  if (plot.kind == PlotOutcome::Kind::kUnavailable) warning = plot.message;
  return {};
}

}  // namespace bondc::experiments
