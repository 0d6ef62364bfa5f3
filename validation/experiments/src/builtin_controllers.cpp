// The built-in controllers of the registry (bondc/experiments/in_tree_controllers.h):
// hand-written ones the experiments run through the same C interface as the
// generated controllers.

#include <array>
#include <optional>
#include <string_view>

#include "bondc/control/controller_abi_export.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/iiwa14_model.h"
#include "bondc/experiments/superposition_standin.h"

namespace bondc::experiments {
namespace {

namespace iiwa = robots::iiwa14;

/// superposition_standin.h on the iiwa 14 with a line trajectory that
/// starts where the robot is at the first step (the flange's position and
/// orientation then; the elbow held there): A metres along `direction` and
/// back, T seconds per stroke, `cycles` times (control/trajectory_line.h).
class LineSuperpositionStandin {
 public:
  static constexpr int kDof = Iiwa14Model::kDof;
  using Vector = Iiwa14Model::Vector;
  using Telemetry = SuperpositionTelemetry;
  static constexpr std::string_view kRobotName = "iiwa";
  static constexpr std::array<double, kDof> kQ0 = {0, 0, 0, 0, 0, 0, 0};
  static constexpr const auto& kTorqueLimits = iiwa::kEffortLimits;

  struct Params {
    SuperpositionGains gains;
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    double A = 0.15, T = 3.0, cycles = 1.0;
  };

  explicit LineSuperpositionStandin(const Params& p) noexcept : p_(p) {}

  void step(double t, const Vector& q, const Vector& qd, Vector& tau, Telemetry* telemetry) noexcept {
    if (!standin_) {
      const spatial::SE3 X0 = Iiwa14Model::flange_pose(q);
      const control::LineTrajectory line(X0.p, X0.R, p_.direction, p_.A, p_.T, static_cast<int>(p_.cycles));
      standin_.emplace(p_.gains, line, q);
    }
    standin_->step(t, q, qd, tau, telemetry);
  }

 private:
  Params p_;
  std::optional<SuperpositionStandin<Iiwa14Model, control::LineTrajectory>> standin_;
};

struct LineStandinDescriptor {
  using Params = LineSuperpositionStandin::Params;
  static constexpr const char* kClass = "superposition_standin";
  static constexpr const auto& kJointNames = iiwa::kJointNames;
  static constexpr const auto& kLowerLimits = iiwa::kLowerLimits;
  static constexpr const auto& kUpperLimits = iiwa::kUpperLimits;
  static constexpr std::array<const char*, 13> kParams = {
      "k_flange", "zeta_flange", "k_elbow", "zeta_elbow", "k_rotation", "zeta_rotation", "beta",
      "direction_x", "direction_y", "direction_z", "A", "T", "cycles"};
  static void write(Params& p, const double* v) {
    p.gains = {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
    p.direction = Eigen::Vector3d(v[7], v[8], v[9]).normalized();
    p.A = v[10];
    p.T = v[11];
    p.cycles = v[12];
  }
  static void read(const Params& p, double* v) {
    const SuperpositionGains& g = p.gains;
    for (const double x : {g.k_flange, g.zeta_flange, g.k_elbow, g.zeta_elbow, g.k_rotation, g.zeta_rotation, g.beta,
                           p.direction.x(), p.direction.y(), p.direction.z(), p.A, p.T, p.cycles})
      *v++ = x;
  }
};

}  // namespace
}  // namespace bondc::experiments

BONDC_REGISTER_CONTROLLER(bondc_builtin_superposition_standin, bondc::experiments::LineSuperpositionStandin,
                          bondc::experiments::LineStandinDescriptor, "superposition_standin", "", "", "");
