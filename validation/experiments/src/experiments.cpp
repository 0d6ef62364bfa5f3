#include "bondc/experiments/experiments.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "bondc/closedloop/controlled_energy.h"
#include "bondc/closedloop/run_setup.h"
#include "bondc/experiments/collision_device.h"
#include "bondc/experiments/iiwa14_model.h"
#include "bondc/experiments/in_tree_controllers.h"
#include "bondc/experiments/metrics.h"
#include "support/install_layout.h"
#include "support/plot_script.h"

namespace bondc::experiments {

namespace {

using Robot = Iiwa14Model;
using Vector = Robot::Vector;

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

// Runs every run of the experiment's scenario file (models/scenarios/) on
// the closed-loop engine, the in-tree controllers from the registry; false
// (and r.error set) when a run cannot be prepared or fails.
bool run_scenarios(ExperimentResult& r, const ExperimentOptions& options, const std::string& file,
                   Eigen::VectorXd& q0) {
  closedloop::RunOverrides overrides;
  overrides.duration = options.duration;
  overrides.no_plots = true;
  overrides.registry = &in_tree_controllers();
  const bool hand = options.device == "hand";
  if (!hand && options.device != "arm") {
    r.error = "unknown device '" + options.device + "' (arm or hand)";
    return false;
  }
  const std::filesystem::path dir =
      options.scenario_dir.empty() ? data_dir() / "models" / "scenarios" : std::filesystem::path(options.scenario_dir);
  std::ostringstream err;
  std::optional<std::vector<closedloop::PreparedRun>> runs =
      closedloop::prepare_runs((dir / file).string(), overrides, err, [&](closedloop::Scenario& s) {
        if (!options.rotors) s.armature.reset();
        for (closedloop::Device& d : s.devices)
          d.params.spring_stiffness = hand ? CollisionDeviceParams::kHandSpring : CollisionDeviceParams::kArmSpring;
      });
  if (!runs) {
    r.error = err.str();
    return false;
  }
  for (closedloop::PreparedRun& run : *runs) {
    const std::string what = r.name + ": " + run.scenario.name;
    if (options.progress) {
      run.setup.progress = [&options, what, next = 1.0, d = run.setup.duration](double t) mutable {
        if (t < next) return;
        options.progress(what + ": " + fmt("%.1f", t) + " / " + fmt("%.1f", d) + " s");
        next += 1.0;
      };
    }
    ControllerRun out;
    out.name = run.scenario.name;
    out.label = run.scenario.label;
    const auto start = std::chrono::steady_clock::now();
    closedloop::LoopResult result = closedloop::execute(run);
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!result.error.empty()) {
      r.error = out.name + ": " + result.error;
      return false;
    }
    out.table = std::move(result.table);
    r.duration = run.setup.duration;
    q0 = run.q0;
    r.runs.push_back(std::move(out));
  }
  return true;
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

// The runs' labels as the summary lists them.
std::string labels(const ExperimentResult& r, const std::vector<std::string>& notes) {
  std::string out;
  for (std::size_t i = 0; i < r.runs.size(); ++i)
    out += (i ? "; " : "") + r.runs[i].label + (i < notes.size() && !notes[i].empty() ? " (" + notes[i] + ")" : "");
  return out;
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

ExperimentResult ch3_line(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "ch3-line";
  Eigen::VectorXd q0;
  if (!run_scenarios(r, options, "ch3_line.toml", q0)) return r;
  const spatial::SE3 X0 = Robot::flange_pose(Vector(q0));
  std::ostringstream md;
  md << "# ch3-line: end-effector on a line, elbow held (sec. 3.5.1)\n\n"
     << "Initial configuration and gains of table F.1; the flange moves "
     << "0.15 m along world x and back, 3 s per stroke, three times (table G.2's "
     << "cosine profile), then holds; the elbow point (origin of iiwa_link_4) is held. "
     << "5 ms control period, zero-order hold. Simulated " << fmt("%.3f", r.duration)
     << " s.\n\nFlange start " << fmt("(%.4f", X0.p.x()) << fmt(", %.4f", X0.p.y())
     << fmt(", %.4f) m.", X0.p.z()) << "\n\n"
     << "Controllers: "
     << labels(r, {"eq. 3.57", "eq. 3.58, plain task torques J^T F",
                   "eq. 3.60, a = 0.3, m_rob = 26.334 kg, the hierarchical passivity check",
                   "eq. 3.58 with the hats: task torques J^T Lambda F, task mass 1 kg"})
     << ".\n\n"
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
  Eigen::VectorXd q0;
  if (!run_scenarios(r, options, "ch3_circle.toml", q0)) return r;
  std::ostringstream md;
  md << "# ch3-circle: circle, elbow and orientation held (sec. 3.5.2)\n\n"
     << "Initial configuration and gains of table F.2; the flange runs a circle of "
     << "0.07 m diameter in the horizontal plane (centre along -x of the start), 5 s per "
     << "turn at constant speed, four turns, then holds; the elbow point and the flange "
     << "orientation are held. 5 ms control period, zero-order hold. Simulated "
     << fmt("%.3f", r.duration) << " s.\n\n"
     << "Controllers: "
     << labels(r, {"eq. 3.62", "eq. 3.63, the reduced gains of table F.2, plain task torques J^T F",
                   "eq. 3.64, a = 0.3, b = 1400", "eq. 3.64, a = 0.3, b = 1400",
                   "eq. 3.63 with the hats: task torques J^T Lambda F, task mass 1 kg and inertia 1 kg m^2"})
     << ".\n\n"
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
  const std::vector<double> force = t.column("contact_force");
  const std::vector<double> stopped = t.column("stopped");
  const std::vector<double> l_c = closedloop::controlled_energy(t);
  const auto contact = static_cast<std::size_t>(
      std::find_if(force.begin(), force.end(), [](double f) { return f > 0.0; }) - force.begin());
  // A run without the collision stop logs no `stopped`: it never stops.
  const auto stop = stopped.empty() ? time.size()
                                    : static_cast<std::size_t>(std::find(stopped.begin(), stopped.end(), 1.0) - stopped.begin());
  if (contact < force.size()) {
    m.contact_time = time[contact];
    const Vector q = Eigen::Map<const Vector>(&t.rows[contact][1]);
    const Vector qd = Eigen::Map<const Vector>(&t.rows[contact][1 + Robot::kDof]);
    m.contact_speed = (Robot::flange_jacobian(q).topRows<3>() * qd).norm();
    m.peak_force = *std::max_element(force.begin() + static_cast<long>(contact), force.end());
    const std::size_t qs = first_sample_at(time, time[contact] + 0.5);
    if (qs < force.size()) m.quasi_static_force = force[qs];
  }
  if (stop < time.size()) m.stop_time = time[stop];
  if (!l_c.empty()) m.max_l_c = *std::max_element(l_c.begin(), l_c.end());
  return m;
}

ExperimentResult ch4_collision(const ExperimentOptions& options) {
  ExperimentResult r;
  r.name = "ch4-collision";
  const bool hand = options.device == "hand";
  Eigen::VectorXd q0;
  if (!run_scenarios(r, options, "ch4_collision.toml", q0)) return r;
  const double k_push = 1500.0;  // the controller's translational stiffness along the push, N/m
  const double bound = std::sqrt(2.0 * k_push * kLMax);
  std::ostringstream md;
  md << "# ch4-collision: the classical collision reaction against the energy budget (secs. 4.2.1, 4.3.4)\n\n"
     << "Initial configuration of table F.1, gains of appendix G.2; the flange moves along "
     << "-x (0.7 m in 4 s, table G.2's profile) towards the collision measurement device "
     << "(" << (hand ? "hand spring, 75 N/mm" : "arm spring, 25 N/mm")
     << ", in series with a 10 mm pad) whose surface is 0.35 m ahead. Classical reaction: stop when any "
     << "joint's external torque estimate (momentum observer, 100 1/s) exceeds 20 N m, "
     << "drives off, brakes on (holding torques = the joint torque limits): run " << r.runs[0].label
     << ". Energy budget: " << r.runs[1].label << ", L_max = 0.52 J, no stop. Simulated "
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
