// A generated controller in KUKA FRI's torque mode: the FRI client SDK
// calls LBRClient::command() once per sample (1 kHz here) while commanding,
// and the override calls the controller's step(). The namespace fri_shape
// is a minimal local stand-in with the shape of the FRI client SDK's types
// used (it is not the SDK): the real ones are
//   class KUKA::FRI::LBRClient { virtual void waitForCommand(); virtual void command();
//                                const LBRState& robotState() const; LBRCommand& robotCommand(); ... };
//   const double* LBRState::getMeasuredJointPosition() const;   // LBRState::NUMBER_OF_JOINTS = 7
//   double LBRState::getSampleTime() const;                      // s
//   void LBRCommand::setJointPosition(const double* values);
//   void LBRCommand::setTorque(const double* values);
//   ClientApplication::step();   // receives the state, calls the client, sends the command
// With the SDK, derive from KUKA::FRI::LBRClient instead and run it with
// a ClientApplication as the SDK's examples do.
//
// FRI measures joint positions only, no velocities: the client estimates
// them by differences of successive samples, low-pass filtered. The
// controller is tests/install/iiwa_fri_hold.bg: no gravity compensation (in
// torque mode the robot adds the commanded torque to its own gravity
// compensation), torques clamped to the URDF's effort limits and their
// change to 2000 N*m/s.
#include "bondc/control/flags.h"
#include "bondc_robot_iiwa14.h"
#include "iiwa_fri_hold.h"
#include "stand_in.h"

namespace fri_shape {

class LBRState {
 public:
  static constexpr int NUMBER_OF_JOINTS = 7;
  const double* getMeasuredJointPosition() const { return measured_; }
  double getSampleTime() const { return sample_time_; }

 private:
  friend class ClientApplication;
  double measured_[NUMBER_OF_JOINTS] = {};
  double sample_time_ = 0.001;
};

class LBRCommand {
 public:
  void setJointPosition(const double* values) {
    for (int i = 0; i < LBRState::NUMBER_OF_JOINTS; ++i) joint_position_[i] = values[i];
  }
  void setTorque(const double* values) {
    for (int i = 0; i < LBRState::NUMBER_OF_JOINTS; ++i) torque_[i] = values[i];
  }

 private:
  friend class ClientApplication;
  double joint_position_[LBRState::NUMBER_OF_JOINTS] = {};
  double torque_[LBRState::NUMBER_OF_JOINTS] = {};
};

class LBRClient {
 public:
  virtual ~LBRClient() = default;
  virtual void waitForCommand() {}
  virtual void command() {}
  const LBRState& robotState() const { return state_; }
  LBRCommand& robotCommand() { return command_; }

 private:
  friend class ClientApplication;
  LBRState state_;
  LBRCommand command_;
};

// The robot's side of one sample: the measured positions in, the client
// called, the commanded torque out.
class ClientApplication {
 public:
  explicit ClientApplication(LBRClient& client) : client_(client) {}
  const double* step(const double* measured, bool commanding) {
    for (int i = 0; i < LBRState::NUMBER_OF_JOINTS; ++i) client_.state_.measured_[i] = measured[i];
    if (commanding) {
      client_.command();
    } else {
      client_.waitForCommand();
    }
    return client_.command_.torque_;
  }

 private:
  LBRClient& client_;
};

}  // namespace fri_shape

namespace {

using Controller = bondc::controllers::IiwaFriHold;
using Vector = Controller::Vector;
namespace iiwa14 = bondc::controllers::robots::iiwa14;

static_assert(Controller::kRobotName == "iiwa");
static_assert(Controller::kDof == fri_shape::LBRState::NUMBER_OF_JOINTS);
static_assert(iiwa14::kJointNames[0] == "iiwa_joint_1" && iiwa14::kJointNames[6] == "iiwa_joint_7");

// The joint velocity from successive position samples: their difference
// over the sample time, through a first-order low-pass of 100 Hz (about
// 1.6 ms of lag, which the damping sees). A non-finite sample leaves the
// estimate as it was, so that one bad sample does not poison the filter.
class VelocityEstimate {
 public:
  void reset(const Vector& q) noexcept {
    q_last_ = q;
    qd_.setZero();
  }
  const Vector& update(const Vector& q, double dt) noexcept {
    if (q.allFinite() && dt > 0.0) {
      const double alpha = dt / (dt + 1.0 / (2.0 * 3.14159265358979 * kCutoff));
      qd_ += alpha * ((q - q_last_) / dt - qd_);
      q_last_ = q;
    }
    return qd_;
  }

 private:
  static constexpr double kCutoff = 100.0;  // Hz
  Vector q_last_ = Vector::Zero(), qd_ = Vector::Zero();
};

class HoldClient : public fri_shape::LBRClient {
 public:
  // COMMANDING_WAIT: torque mode wants a position and a torque from the
  // first sample on; the estimate starts here.
  void waitForCommand() override {
    const Vector q = Eigen::Map<const Vector>(robotState().getMeasuredJointPosition());
    velocity_.reset(q);
    position_ = q;
    robotCommand().setJointPosition(position_.data());
    const Vector zero = Vector::Zero();
    robotCommand().setTorque(zero.data());
  }

  // COMMANDING_ACTIVE, once per sample: no allocation, no exception.
  void command() override {
    const double dt = robotState().getSampleTime();
    const Vector q = Eigen::Map<const Vector>(robotState().getMeasuredJointPosition());
    const Vector& qd = velocity_.update(q, dt);
    Vector tau;
    controller_.step(time_, q, qd, tau, &telemetry_);  // a NaN in q: the last command, flagged
    time_ += dt;
    if (q.allFinite()) position_ = q;
    robotCommand().setJointPosition(position_.data());  // the measured position: torque mode overlays it
    robotCommand().setTorque(tau.data());
  }

  bool faulted() const noexcept {
    return bondc::control::Flags::from_telemetry(telemetry_.flags).has(bondc::control::Flag::kNonFiniteInput);
  }
  const Controller::Telemetry& telemetry() const { return telemetry_; }

 private:
  Controller controller_;
  Controller::Telemetry telemetry_;
  VelocityEstimate velocity_;
  Vector position_ = Vector::Zero();
  double time_ = 0.0;
};

}  // namespace

int main() {
  // The arm starts 0.1 rad from q0 in joint 2; the joint spring pulls it back.
  Vector start = Eigen::Map<const Vector>(Controller::kQ0.data());
  start[1] += 0.1;
  stand_in::Arm<7> arm({&iiwa14::mass_matrix, &iiwa14::coriolis_torques, nullptr}, start);
  HoldClient client;
  fri_shape::ClientApplication app(client);
  app.step(arm.q().data(), false);
  return stand_in::run_stand_in("fri_client_command", arm, Controller::kTorqueLimits, 1000, 800, 0.001,
                                [&](int, const Vector& q, const Vector&, Vector& tau) {
                                  tau = Eigen::Map<const Vector>(app.step(q.data(), true));
                                  return stand_in::Outcome{client.faulted(), false, client.telemetry().storage};
                                });
}
