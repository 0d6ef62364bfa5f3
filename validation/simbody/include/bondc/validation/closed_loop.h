#pragma once
/// @file
/// Running a joint-torque controller in closed loop with a SimbodyPlant, and
/// logging the run.

#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "bondc/validation/simbody_plant.h"

namespace bondc::validation {

/// One logged instant: time (s), joint state, the torque held from this
/// instant on, kinetic and potential energy (J).
struct SimulationSample {
  /// Time, s.
  double t = 0.0;
  /// Joint positions, rad or m.
  Eigen::VectorXd q;
  /// Joint velocities, rad/s or m/s.
  Eigen::VectorXd qd;
  /// Joint torques held from t on, N m or N.
  Eigen::VectorXd tau;
  /// Kinetic energy, J.
  double kinetic = 0.0;
  /// Gravitational potential energy, J.
  double potential = 0.0;
};

/// The record of a run.
struct SimulationLog {
  /// Joint names, for the CSV header.
  std::vector<std::string> joint_names;
  /// One sample per controller period, from the start time to the end.
  std::vector<SimulationSample> samples;

  /// Writes `t, q_<joint>..., qd_<joint>..., tau_<joint>..., kinetic,
  /// potential` with one row per sample. Returns an empty string or an error
  /// message naming the file.
  [[nodiscard]] std::string write_csv(const std::string& path) const;
};

/// Options of run_closed_loop().
struct ClosedLoopOptions {
  /// Simulated time, s.
  double duration = 1.0;
  /// Controller period, s: torques are held constant (zero-order hold) between
  /// samples, as on the real robot's 5 ms interface.
  double controller_period = 0.005;
};

namespace detail {
template <class C, class = void>
struct ControllerVector {
  using type = Eigen::VectorXd;
};
template <class C>
struct ControllerVector<C, std::void_t<typename C::Vector>> {
  using type = typename C::Vector;
};
}  // namespace detail

/// Runs `controller` against `plant` from the plant's current state: at each
/// sample t_k = t_0 + k T it reads (q, qd), calls
/// `controller.step(t_k, q, qd, tau)`, logs, holds tau and integrates to
/// t_{k+1}. The controller's vectors are `Controller::Vector` when it declares
/// one (e.g. a fixed-size Eigen vector), otherwise Eigen::VectorXd.
template <class Controller>
SimulationLog run_closed_loop(SimbodyPlant& plant, Controller& controller,
                              const ClosedLoopOptions& options) {
  using Vector = typename detail::ControllerVector<Controller>::type;
  SimulationLog log;
  log.joint_names = plant.joint_names();
  const double t0 = plant.time();
  const auto steps = static_cast<long>(std::llround(options.duration / options.controller_period));
  Vector q = plant.q();
  Vector qd = plant.qd();
  Vector tau = plant.q();  // sized like q; overwritten by the controller
  for (long k = 0; k <= steps; ++k) {
    const double t = t0 + static_cast<double>(k) * options.controller_period;
    q = plant.q();
    qd = plant.qd();
    controller.step(t, q, qd, tau);
    const Eigen::VectorXd tau_dyn = tau;
    plant.set_joint_torques(tau_dyn);
    log.samples.push_back(SimulationSample{t, plant.q(), plant.qd(), tau_dyn,
                                           plant.current_kinetic_energy(),
                                           plant.current_potential_energy()});
    if (k < steps) {
      plant.advance_to(t0 + static_cast<double>(k + 1) * options.controller_period);
    }
  }
  return log;
}

}  // namespace bondc::validation
