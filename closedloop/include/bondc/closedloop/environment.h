#pragma once
/// @file
/// A scenario's environment and joint physics as external force elements
/// of the Simbody plant (validation/simbody_plant.h): wrench profiles on
/// links, frictionless planes, the measuring device of chapter 4, and the
/// joints' friction and position stops. Each element also reports its
/// stored energy and the power it delivers to the robot, so that the
/// runner can close the plant's energy balance:
///   work of the drives + external work = change of (kinetic + gravity +
///   stored elastic energy) + dissipation (>= 0).
///
/// The elements get link poses and point velocities from `kinematics`, a
/// second plant of the same URDF (reference computations only), so that
/// they never touch the state being integrated.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/closedloop/scenario.h"
#include "bondc/validation/simbody_plant.h"

namespace bondc::closedloop {

/// What the runner's log reads of an element at one state.
struct EnvironmentReading {
  double energy = 0.0;  ///< elastic energy stored, J
  /// Power delivered to the robot by the element's part that is neither
  /// conservative nor dissipation (a prescribed wrench), W.
  double power = 0.0;
  double force = 0.0;   ///< contact force magnitude, N (0 without contact)
};

/// An element with energy bookkeeping.
class EnvironmentElement : public validation::ExternalForceElement {
 public:
  /// The element at (t, q, qd), from one evaluation of its kinematics.
  [[nodiscard]] virtual EnvironmentReading read(double t, const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& qd) const = 0;
};

/// The elements of `scenario` for a robot with the given joint position
/// limits and `dof` joints (friction and stops are per joint).
std::vector<std::shared_ptr<const EnvironmentElement>> make_environment(
    const Scenario& scenario, std::shared_ptr<const validation::SimbodyPlant> kinematics, int dof,
    const Eigen::VectorXd& lower_limits, const Eigen::VectorXd& upper_limits);

/// The C^1 ramp of a wrench profile: 0 before start, 1 from start + ramp to
/// end - ramp, smoothstep between (3 s^2 - 2 s^3).
[[nodiscard]] double wrench_envelope(const WrenchLoad& load, double t) noexcept;

}  // namespace bondc::closedloop
