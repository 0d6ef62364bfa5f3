// A generated controller in libfranka's torque loop: franka::Robot::control()
// calls a callback Torques(const RobotState&, Duration) at 1 kHz, and the
// callback calls the controller's step(). The namespace franka_shape is a
// minimal local stand-in with the shape of the libfranka types used (it is
// not libfranka): the real signatures are
//   void franka::Robot::control(std::function<franka::Torques(const franka::RobotState&,
//                                                               franka::Duration)> control_callback, ...);
//   struct franka::Torques { std::array<double, 7> tau_J; bool motion_finished; };
//   franka::Torques franka::MotionFinished(franka::Torques command);
//   struct franka::RobotState { std::array<double, 7> q, dq; ... };
//   double franka::Duration::toSec() const noexcept;   // the time since the last callback
// With libfranka, replace franka_shape by franka and pass the callback to
// robot.control(callback).
//
// The controller is tests/install/panda_hold.bg: no gravity compensation
// (Franka's torque interface expects the torque without gravity, which the
// robot compensates), torques clamped to the URDF's effort limits and their
// change to 1000 N*m/s.
#include <array>

#include "bondc/control/flags.h"
#include "bondc_robot_panda.h"
#include "panda_hold.h"
#include "stand_in.h"

namespace franka_shape {

struct Duration {
  double seconds = 0.0;
  double toSec() const noexcept { return seconds; }
};

struct RobotState {
  std::array<double, 7> q{}, dq{};
};

struct Torques {
  std::array<double, 7> tau_J{};
  bool motion_finished = false;
};

inline Torques MotionFinished(Torques command) {
  command.motion_finished = true;
  return command;
}

}  // namespace franka_shape

namespace {

using Controller = bondc::controllers::PandaHold;
namespace panda = bondc::controllers::robots::panda;

// The model's joint order is the URDF's, panda_joint1 ... panda_joint7, the
// order of RobotState::q: no mapping needed, which the compiler checks.
static_assert(Controller::kRobotName == "panda");
static_assert(Controller::kDof == 7);
static_assert(panda::kJointNames[0] == "panda_joint1" && panda::kJointNames[6] == "panda_joint7");

// The control callback: everything it needs is a member, made before
// robot.control() starts; operator() allocates nothing and cannot throw.
class TorqueCallback {
 public:
  franka_shape::Torques operator()(const franka_shape::RobotState& state, franka_shape::Duration period) noexcept {
    time_ += period.toSec();  // 0 at the first call
    const Controller::Vector q = Eigen::Map<const Controller::Vector>(state.q.data());
    const Controller::Vector qd = Eigen::Map<const Controller::Vector>(state.dq.data());
    Controller::Vector tau;
    controller_.step(time_, q, qd, tau, &telemetry_);  // clamped to kTorqueLimits
    franka_shape::Torques command;
    Eigen::Map<Controller::Vector>(command.tau_J.data()) = tau;
    // A non-finite measurement: step() held its last command; send it once
    // more and end the motion (robot.control() returns).
    if (faulted()) return franka_shape::MotionFinished(command);
    return command;
  }
  bool faulted() const noexcept {
    return bondc::control::Flags::from_telemetry(telemetry_.flags).has(bondc::control::Flag::kNonFiniteInput);
  }
  const Controller::Telemetry& telemetry() const { return telemetry_; }

 private:
  Controller controller_;  // the model's default parameters
  Controller::Telemetry telemetry_;
  double time_ = 0.0;
};

}  // namespace

int main() {
  // The arm starts 0.1 rad from q0 in joint 2; the spring pulls it back.
  Eigen::Map<const Controller::Vector> q0(Controller::kQ0.data());
  Controller::Vector start = q0;
  start[1] += 0.1;
  stand_in::Arm<7> arm({&panda::mass_matrix, &panda::coriolis_torques, nullptr}, start);
  TorqueCallback callback;
  franka_shape::RobotState state;
  return stand_in::run_stand_in(
      "franka_torque_callback", arm, Controller::kTorqueLimits, 1000, 800, 0.001,
      [&](int k, const Controller::Vector& q, const Controller::Vector& qd, Controller::Vector& tau) {
        Eigen::Map<Controller::Vector>(state.q.data()) = q;
        Eigen::Map<Controller::Vector>(state.dq.data()) = qd;
        const franka_shape::Torques command = callback(state, {k == 0 ? 0.0 : 0.001});
        tau = Eigen::Map<const Controller::Vector>(command.tau_J.data());
        return stand_in::Outcome{callback.faulted(), command.motion_finished, callback.telemetry().storage};
      });
}
