#include "bondc/closedloop/engine.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <random>

#include "bondc/control/momentum_observer.h"

namespace bondc::closedloop {

namespace {

const char* const kPlantColumns[] = {"saturated",          "kinetic",       "potential",     "robot_kinetic",
                                     "environment_energy", "contact_force", "plant_work",    "external_work",
                                     "plant_balance",      "controller_received"};

// The trapezoidal integral of a power sampled once per period.
struct SampledEnergy {
  double value = 0.0, last = 0.0;
  bool started = false;
  void add(double power, double period) {
    if (started) value += 0.5 * period * (power + last);
    last = power;
    started = true;
  }
};

// The sum over the environment's elements at one state.
EnvironmentReading read_environment(const LoopSetup& s, double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  EnvironmentReading sum;
  for (const auto& e : s.environment) {
    const EnvironmentReading r = e->read(t, q, qd);
    sum.energy += r.energy;
    sum.power += r.power;
    sum.force += r.force;
  }
  return sum;
}

// The collision stop's observer on the robot alone, with the rotors.
class StopMonitor {
 public:
  StopMonitor(const LoopSetup& setup, const validation::SimbodyPlant& robot, int n)
      : stop_(*setup.collision_stop),
        robot_(robot),
        armature_(setup.armature.size() == n ? setup.armature : Eigen::VectorXd::Zero(n)),
        observer_(stop_.observer_gain, setup.period, n) {}
  // beta = C^T qd - g at (q, qd), g given.
  Eigen::VectorXd beta(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& g) const {
    return robot_.coriolis_transpose(q, qd) - g;
  }
  Eigen::VectorXd momentum(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    return robot_.mass_matrix(q) * qd + armature_.cwiseProduct(qd);
  }
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    observer_.reset(momentum(q, qd), beta(q, qd, robot_.gravity_torques(q)));
  }
  void update(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau_held) {
    observer_.update(momentum(q, qd), beta(q, qd, robot_.gravity_torques(q)), tau_held);
  }
  const Eigen::VectorXd& estimate() const { return observer_.estimate(); }
  // Stops (and engages the brakes) the first time the estimate exceeds the
  // threshold.
  void check(Plant& plant) {
    if (stopped_ || !(estimate().cwiseAbs().maxCoeff() > stop_.threshold)) return;
    stopped_ = true;
    if (stop_.brake_torque.size() == estimate().size()) plant.engage_brakes(stop_.brake_torque, stop_.slip_velocity);
  }
  bool stopped() const { return stopped_; }

 private:
  const CollisionStop& stop_;
  const validation::SimbodyPlant& robot_;
  Eigen::VectorXd armature_;
  control::MomentumObserver<Eigen::Dynamic> observer_;
  bool stopped_ = false;
};

}  // namespace

std::vector<std::string> loop_columns(int dof, const std::vector<std::string>& telemetry, bool collision_stop) {
  std::vector<std::string> c{"t"};
  for (const char* prefix : {"q_", "qd_", "tau_"})
    for (int i = 0; i < dof; ++i) c.push_back(prefix + std::to_string(i + 1));
  c.insert(c.end(), std::begin(kPlantColumns), std::end(kPlantColumns));
  if (collision_stop) {
    for (int i = 0; i < dof; ++i) c.push_back("tau_ext_" + std::to_string(i + 1));
    c.insert(c.end(), {"tau_ext_max", "stopped", "locked_joints", "brake_lock_energy"});
  }
  for (const std::string& name : telemetry) c.push_back("tm_" + name);
  if (std::find(telemetry.begin(), telemetry.end(), "storage") != telemetry.end()) c.push_back("controller_balance");
  return c;
}

LoopResult run_loop(Plant& plant, const validation::SimbodyPlant& robot,
                    const bondc_controller_abi& abi, void* controller, const LoopSetup& setup) {
  const int n = abi.dof;
  std::vector<std::string> telemetry(abi.telemetry_names, abi.telemetry_names + abi.n_telemetry);
  auto field = [&](const char* name) {
    auto it = std::find(telemetry.begin(), telemetry.end(), name);
    return it == telemetry.end() ? -1 : static_cast<int>(it - telemetry.begin());
  };
  const int storage = field("storage"), reference = field("reference_power");
  LoopResult result;
  result.table.columns = loop_columns(n, telemetry, setup.collision_stop.has_value());
  std::optional<StopMonitor> stop;
  if (setup.collision_stop) stop.emplace(setup, robot, n);

  std::mt19937_64 rng(setup.noise_seed);
  std::normal_distribution<double> noise_q(0.0, setup.noise_q > 0.0 ? setup.noise_q : 1.0);
  std::normal_distribution<double> noise_qd(0.0, setup.noise_qd > 0.0 ? setup.noise_qd : 1.0);
  const double t0 = plant.time();
  const auto steps = static_cast<long>(std::llround(setup.duration / setup.period));
  const long progress_every = std::max(1L, steps / 100);
  Eigen::VectorXd q_m(n), qd_m(n), tau(n), tau_prev = Eigen::VectorXd::Zero(n), q_prev, g_prev = tau_prev;
  std::vector<double> tm(std::size_t(abi.n_telemetry), 0.0);
  double work = 0.0, received = 0.0, energy0 = 0.0, storage0 = 0.0;
  SampledEnergy external, supplied;  // by the wrenches; by the moving equilibria
  for (long k = 0; k <= steps; ++k) {
    const double t = t0 + static_cast<double>(k) * setup.period;
    const Eigen::VectorXd q = plant.q(), qd = plant.qd();
    if (!q.allFinite() || !qd.allFinite()) {
      result.error = "the plant's state became non-finite before t = " + std::to_string(t) + " s";
      break;
    }
    const EnvironmentReading env = read_environment(setup, t, q, qd);
    external.add(env.power, setup.period);
    if (k > 0) {
      work += tau_prev.dot(q - q_prev);
      received -= (tau_prev - g_prev).dot(q - q_prev);
    }
    q_m = q;
    qd_m = qd;
    for (int i = 0; i < n && setup.noise_q > 0.0; ++i) q_m[i] += noise_q(rng);
    for (int i = 0; i < n && setup.noise_qd > 0.0; ++i) qd_m[i] += noise_qd(rng);
    // The observer reads what the controller reads, and the held torque.
    if (stop && k == 0) stop->reset(q_m, qd_m);
    else if (stop) stop->update(q_m, qd_m, tau_prev);
    if (stop) stop->check(plant);
    const bool drives_off = stop && stop->stopped();
    abi.step(controller, t, q_m.data(), qd_m.data(), tau.data(), tm.empty() ? nullptr : tm.data());
    bool saturated = false;
    for (int i = 0; i < n; ++i) {
      // A non-finite command is never applied; the generated controllers
      // already hold their last finite one, so this only guards the plant.
      if (!std::isfinite(tau[i])) tau[i] = 0.0;
      if (setup.torque_limits.size() == n && std::abs(tau[i]) > setup.torque_limits[i]) {
        tau[i] = std::copysign(setup.torque_limits[i], tau[i]);
        saturated = true;
      }
    }
    if (drives_off) {
      tau.setZero();
      saturated = false;
    }
    const double kinetic = plant.current_kinetic_energy(), potential = plant.current_potential_energy();
    const double energy = kinetic + potential + env.energy;
    if (k == 0) {
      energy0 = energy;
      if (storage >= 0) storage0 = tm[std::size_t(storage)];
    }
    if (reference >= 0) supplied.add(tm[std::size_t(reference)], setup.period);
    std::vector<double> row;
    row.reserve(result.table.columns.size());
    row.push_back(t);
    for (const Eigen::VectorXd* v : std::initializer_list<const Eigen::VectorXd*>{&q, &qd, &tau})
      row.insert(row.end(), v->data(), v->data() + n);
    row.insert(row.end(), {saturated ? 1.0 : 0.0, kinetic, potential, robot.kinetic_energy(q_m, qd_m), env.energy,
                           env.force, work, external.value, work + external.value - (energy - energy0), received});
    if (stop) {
      row.insert(row.end(), stop->estimate().data(), stop->estimate().data() + n);
      row.insert(row.end(), {stop->estimate().cwiseAbs().maxCoeff(), drives_off ? 1.0 : 0.0,
                             static_cast<double>(plant.locked_joints()), plant.brake_lock_energy()});
    }
    row.insert(row.end(), tm.begin(), tm.end());
    if (storage >= 0) row.push_back(received + supplied.value - (tm[std::size_t(storage)] - storage0));
    result.table.rows.push_back(std::move(row));
    result.cycles = k + 1;

    plant.set_joint_torques(tau);
    tau_prev = tau;
    q_prev = q;
    // Drives off: the controller's port is disconnected.
    g_prev = drives_off ? Eigen::VectorXd::Zero(n) : robot.gravity_torques(q);
    if (setup.progress && k % progress_every == 0) setup.progress(t);
    if (k == steps) break;
    try {
      plant.advance_to(t0 + static_cast<double>(k + 1) * setup.period);
    } catch (const std::exception& e) {
      result.error = "the plant's integration failed after t = " + std::to_string(t) + " s: " + e.what();
      break;
    }
  }
  return result;
}

}  // namespace bondc::closedloop
