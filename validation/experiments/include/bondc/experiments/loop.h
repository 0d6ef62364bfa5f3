#pragma once
/// @file
/// The experiments' closed loop: any joint-torque controller with
/// `step(t, q, qd, tau)` or `step(t, q, qd, tau, telemetry*)` on the
/// Simbody plant, at a fixed controller period with zero-order hold,
/// optionally with the collision device and the classical collision
/// reaction of sec. 4.2.1 (momentum observer, stop with brakes), logging
/// one row per control cycle.
///
/// Telemetry is logged when the controller declares `Telemetry` and takes a
/// pointer to it; the telemetry type must provide
/// `for_each(f)` calling f(std::string_view name, double value) for every
/// field, in a fixed order. Its columns are named "tm_" + name.
///
/// Columns: t; q_i, qd_i, tau_i (the torque held from t on); kinetic,
/// potential (plant, J); device_penetration (m), device_force (N),
/// device_energy (J); tau_ext_i and tau_ext_max (observer estimate, N m);
/// stopped (1 from the cycle the stop triggered), locked_joints,
/// brake_lock_energy (J); plant_work (J, the work of the held torques so
/// far, exact under zero-order hold); plant_balance (J, plant_work minus
/// the change of kinetic + gravitational + device energy: 0 up to the
/// integrator's error without brakes, >= 0 with them);
/// controller_received (J, sum over past cycles of -(tau - g(q))^T dq, the
/// energy the controller received from the robot, gravity compensation
/// excluded); then the telemetry, and when the telemetry has a field
/// "storage", controller_balance = controller_received minus the change of
/// the storage (>= 0 for a passive controller), plus, when it also has a
/// field "reference_power" (the power a moving equilibrium supplies), that
/// power's integral by the trapezoidal rule: the energy balance of the
/// controller over both its ports, the robot's and the trajectory's.

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bondc/control/momentum_observer.h"
#include "bondc/experiments/collision_device.h"
#include "bondc/experiments/table.h"
#include "bondc/validation/simbody_plant.h"

namespace bondc::experiments {

/// The classical collision reaction of sec. 4.2.1: stop with brakes when
/// any joint's external torque estimate exceeds `threshold`.
struct ClassicalStop {
  /// Detection threshold on |tau_ext,i|, N m (sec. 4.2.1: 20 N m).
  double threshold = 20.0;
  /// Momentum observer gain, 1/s (K_O T = 0.5 at 5 ms).
  double observer_gain = 100.0;
  /// Brake torque per joint, N m (empty: no brakes, only the stop).
  Eigen::VectorXd brake_torque;
  /// Brake slip velocity of the regularised friction, rad/s.
  double slip_velocity = 0.01;
};

/// Options of run_loop().
struct LoopOptions {
  /// Simulated time, s.
  double duration = 1.0;
  /// Controller period, s.
  double period = 0.005;
  /// The device, if any (it must also be in the plant's external forces).
  const CollisionDevice* device = nullptr;
  /// The classical reaction, if enabled.
  bool classical_stop = false;
  ClassicalStop stop;
  /// Called about once per simulated second with the time (progress).
  std::function<void(double)> progress;
};

namespace detail {
template <class C>
concept StepsWithTelemetry =
    requires(C& c, double t, const typename C::Vector& v, typename C::Vector& tau,
             typename C::Telemetry* tm) { c.step(t, v, v, tau, tm); };
}  // namespace detail

/// Runs `controller` on `plant` from the plant's current state. `Robot`
/// gives the model the observer and the gravity-compensation accounting
/// use (e.g. Iiwa14Model).
template <class Robot, class Controller>
Table run_loop(validation::SimbodyPlant& plant, Controller& controller, const LoopOptions& options) {
  using Vector = typename Robot::Vector;
  constexpr int n = Robot::kDof;
  Table table;
  table.columns.push_back("t");
  for (const char* prefix : {"q_", "qd_", "tau_"}) {
    for (int i = 0; i < n; ++i) {
      table.columns.push_back(prefix + std::to_string(i + 1));
    }
  }
  for (const char* c : {"kinetic", "potential", "device_penetration", "device_force",
                        "device_energy"}) {
    table.columns.push_back(c);
  }
  for (int i = 0; i < n; ++i) {
    table.columns.push_back("tau_ext_" + std::to_string(i + 1));
  }
  for (const char* c : {"tau_ext_max", "stopped", "locked_joints", "brake_lock_energy",
                        "plant_work", "plant_balance", "controller_received"}) {
    table.columns.push_back(c);
  }
  bool has_storage = false, has_reference = false;
  std::size_t storage_field = 0, reference_field = 0;
  if constexpr (detail::StepsWithTelemetry<Controller>) {
    std::size_t k = 0;
    typename Controller::Telemetry probe{};
    probe.for_each([&](std::string_view name, double) {
      table.columns.push_back("tm_" + std::string(name));
      if (name == "storage") {
        has_storage = true;
        storage_field = k;
      }
      if (name == "reference_power") {
        has_reference = true;
        reference_field = k;
      }
      ++k;
    });
    if (has_storage) {
      table.columns.push_back("controller_balance");
    }
  }

  control::MomentumObserver<n> observer(&Robot::mass, &Robot::gravity,
                                        &Robot::coriolis_transpose,
                                        options.stop.observer_gain, options.period);
  const double t0 = plant.time();
  const auto steps = static_cast<long>(std::llround(options.duration / options.period));
  Vector q = plant.q();
  Vector qd = plant.qd();
  Vector tau = Vector::Zero();
  Vector tau_prev = Vector::Zero();
  Vector q_prev = q;
  Vector g_prev = Vector::Zero();
  observer.reset(q, qd);
  bool stopped = false;
  double work = 0.0;
  double received = 0.0;
  double energy0 = 0.0;
  double storage0 = 0.0;
  double reference_supplied = 0.0, reference_power_prev = 0.0;
  double next_progress = t0 + 1.0;
  std::vector<double> telemetry_values;
  for (long k = 0; k <= steps; ++k) {
    const double t = t0 + static_cast<double>(k) * options.period;
    q = plant.q();
    qd = plant.qd();
    if (k > 0) {
      work += tau_prev.dot(q - q_prev);
      received -= (tau_prev - g_prev).dot(q - q_prev);
      observer.update(q, qd, tau_prev);
    }
    const Vector& tau_ext = observer.estimate();
    const double tau_ext_max = tau_ext.cwiseAbs().maxCoeff();
    if (options.classical_stop && !stopped && tau_ext_max > options.stop.threshold) {
      stopped = true;
      if (options.stop.brake_torque.size() == n) {
        plant.engage_brakes(options.stop.brake_torque, options.stop.slip_velocity);
      }
    }
    telemetry_values.clear();
    if constexpr (detail::StepsWithTelemetry<Controller>) {
      typename Controller::Telemetry tm{};
      controller.step(t, q, qd, tau, &tm);
      tm.for_each([&](std::string_view, double v) { telemetry_values.push_back(v); });
    } else {
      controller.step(t, q, qd, tau);
    }
    // After the stop the drives are off (STOP 0): no motor torque.
    if (stopped) {
      tau.setZero();
    }
    DeviceReading reading;
    if (options.device != nullptr) {
      reading = options.device->read(Eigen::VectorXd(q));
    }
    const double kinetic = plant.current_kinetic_energy();
    const double potential = plant.current_potential_energy();
    const double energy = kinetic + potential + reading.energy;
    if (k == 0) {
      energy0 = energy;
      if (has_storage) {
        storage0 = telemetry_values[storage_field];
      }
    }
    std::vector<double> row;
    row.reserve(table.columns.size());
    row.push_back(t);
    for (const Vector* v : {&q, &qd, &tau}) {
      row.insert(row.end(), v->data(), v->data() + n);
    }
    row.insert(row.end(), {kinetic, potential, reading.penetration, reading.force, reading.energy});
    row.insert(row.end(), tau_ext.data(), tau_ext.data() + n);
    row.insert(row.end(), {tau_ext_max, stopped ? 1.0 : 0.0,
                           static_cast<double>(plant.locked_joints()), plant.brake_lock_energy(),
                           work, work - (energy - energy0), received});
    row.insert(row.end(), telemetry_values.begin(), telemetry_values.end());
    if (has_reference) {
      const double p = telemetry_values[reference_field];
      if (k > 0) {
        reference_supplied += 0.5 * options.period * (p + reference_power_prev);
      }
      reference_power_prev = p;
    }
    if (has_storage) {
      row.push_back(received + reference_supplied - (telemetry_values[storage_field] - storage0));
    }
    table.rows.push_back(std::move(row));

    plant.set_joint_torques(Eigen::VectorXd(tau));
    tau_prev = tau;
    q_prev = q;
    g_prev = stopped ? Vector::Zero() : Robot::gravity(q);
    if (options.progress && t >= next_progress) {
      options.progress(t);
      next_progress += 1.0;
    }
    if (k < steps) {
      plant.advance_to(t0 + static_cast<double>(k + 1) * options.period);
    }
  }
  return table;
}

}  // namespace bondc::experiments
