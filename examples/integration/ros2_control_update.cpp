// A generated controller as a ros2_control controller: the controller
// manager calls update(time, period) in its real-time loop (1 kHz here),
// and update() reads the joints' position and velocity state interfaces,
// calls the controller's step() and writes the effort command interfaces.
// The namespace ros2_control_shape is a minimal local stand-in with the
// shape of the ros2_control types used (it is not ros2_control): the real
// ones are
//   virtual controller_interface::return_type
//       controller_interface::ControllerInterface::update(const rclcpp::Time& time,
//                                                         const rclcpp::Duration& period);
//   virtual InterfaceConfiguration command_interface_configuration() const;   // "<joint>/effort"
//   virtual InterfaceConfiguration state_interface_configuration() const;     // "<joint>/position", ...
//   CallbackReturn on_activate(const rclcpp_lifecycle::State& previous_state);
//   std::vector<hardware_interface::LoanedCommandInterface> command_interfaces_;   // members
//   std::vector<hardware_interface::LoanedStateInterface> state_interfaces_;
//   std::optional<double> LoanedStateInterface::get_optional() const;          // Jazzy and later
//   [[nodiscard]] bool LoanedCommandInterface::set_value(const double& value);
//   const std::string& get_prefix_name() const;   // the joint
//   const std::string& get_interface_name() const;  // "position", "velocity", "effort"
// With ros2_control, derive from controller_interface::ControllerInterface,
// export the class with pluginlib, and list the joints in the controller's
// parameters.
//
// The loaned interfaces come in the hardware's order, and the joints list
// in the user's: on_activate() (not real-time) finds each of the model's
// joints by name, and update() goes through those indices. The controller
// is tests/install/arm6_hold.bg (a 6-joint arm, gravity compensated by the
// controller, as an effort interface without the robot's own compensation
// needs).
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arm6_hold.h"
#include "bondc/control/flags.h"
#include "bondc_robot_arm6.h"
#include "stand_in.h"

namespace ros2_control_shape {

struct Time {
  double s = 0.0;
  double seconds() const { return s; }
};
using Duration = Time;

enum class return_type : std::uint8_t { OK = 0, ERROR = 1 };
enum class CallbackReturn { SUCCESS, FAILURE };

// A loaned interface: a joint's named value in the hardware.
class LoanedInterface {
 public:
  LoanedInterface(std::string joint, std::string interface, double* value)
      : joint_(std::move(joint)), interface_(std::move(interface)), value_(value) {}
  const std::string& get_prefix_name() const { return joint_; }
  const std::string& get_interface_name() const { return interface_; }

 protected:
  std::string joint_, interface_;
  double* value_;
};

class LoanedStateInterface : public LoanedInterface {
 public:
  using LoanedInterface::LoanedInterface;
  std::optional<double> get_optional() const { return *value_; }
};

class LoanedCommandInterface : public LoanedInterface {
 public:
  using LoanedInterface::LoanedInterface;
  [[nodiscard]] bool set_value(double value) {
    *value_ = value;
    return true;
  }
};

class ControllerInterface {
 public:
  virtual ~ControllerInterface() = default;
  virtual std::vector<std::string> command_interface_configuration() const = 0;
  virtual std::vector<std::string> state_interface_configuration() const = 0;
  virtual CallbackReturn on_activate() = 0;
  virtual return_type update(const Time& time, const Duration& period) = 0;

  // The controller manager's part: lends the claimed interfaces.
  void assign_interfaces(std::vector<LoanedCommandInterface>&& command, std::vector<LoanedStateInterface>&& state) {
    command_interfaces_ = std::move(command);
    state_interfaces_ = std::move(state);
  }

 protected:
  std::vector<LoanedCommandInterface> command_interfaces_;
  std::vector<LoanedStateInterface> state_interfaces_;
};

}  // namespace ros2_control_shape

namespace {

using Controller = bondc::controllers::Arm6Hold;
using Vector = Controller::Vector;
namespace arm6 = bondc::controllers::robots::arm6;
namespace rc = ros2_control_shape;

class BondcController : public rc::ControllerInterface {
 public:
  // `joints`: the controller's joints parameter, in any order.
  explicit BondcController(std::vector<std::string> joints) : joints_(std::move(joints)) {}

  std::vector<std::string> command_interface_configuration() const override { return names({"effort"}); }
  std::vector<std::string> state_interface_configuration() const override { return names({"position", "velocity"}); }

  // Not real-time: the index of each of the model's joints' interfaces.
  rc::CallbackReturn on_activate() override {
    for (int i = 0; i < Controller::kDof; ++i) {
      const std::string joint(arm6::kJointNames[i]);
      position_[i] = find(state_interfaces_, joint, "position");
      velocity_[i] = find(state_interfaces_, joint, "velocity");
      effort_[i] = find(command_interfaces_, joint, "effort");
      if (position_[i] < 0 || velocity_[i] < 0 || effort_[i] < 0) return rc::CallbackReturn::FAILURE;
    }
    started_ = false;
    return rc::CallbackReturn::SUCCESS;
  }

  // Real-time: no allocation, no exception, no I/O.
  rc::return_type update(const rc::Time& time, const rc::Duration&) override {
    if (!started_) start_ = time.seconds();
    started_ = true;
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    Vector q, qd, tau;
    for (int i = 0; i < Controller::kDof; ++i) {
      q[i] = state_interfaces_[position_[i]].get_optional().value_or(kNaN);  // unreadable: a fault
      qd[i] = state_interfaces_[velocity_[i]].get_optional().value_or(kNaN);
    }
    controller_.step(time.seconds() - start_, q, qd, tau, &telemetry_);  // a NaN: the last command, flagged
    bool written = true;
    for (int i = 0; i < Controller::kDof; ++i) written = command_interfaces_[effort_[i]].set_value(tau[i]) && written;
    return written && !faulted() ? rc::return_type::OK : rc::return_type::ERROR;
  }

  bool faulted() const noexcept {
    return bondc::control::Flags::from_telemetry(telemetry_.flags).has(bondc::control::Flag::kNonFiniteInput);
  }
  const Controller::Telemetry& telemetry() const { return telemetry_; }

 private:
  std::vector<std::string> names(const std::vector<std::string>& interfaces) const {
    std::vector<std::string> out;
    for (const std::string& joint : joints_)
      for (const std::string& interface : interfaces) out.push_back(joint + "/" + interface);
    return out;
  }

  template <class Interface>
  static int find(const std::vector<Interface>& interfaces, const std::string& joint, const std::string& name) {
    for (std::size_t j = 0; j < interfaces.size(); ++j)
      if (interfaces[j].get_prefix_name() == joint && interfaces[j].get_interface_name() == name)
        return static_cast<int>(j);
    return -1;
  }

  std::vector<std::string> joints_;
  std::array<int, Controller::kDof> position_{}, velocity_{}, effort_{};
  Controller controller_;
  Controller::Telemetry telemetry_;
  double start_ = 0.0;
  bool started_ = false;
};

}  // namespace

int main() {
  // The hardware lists its joints last to first; the joints parameter
  // names them in yet another order. Neither is the model's.
  constexpr int n = Controller::kDof;
  std::array<double, n> position{}, velocity{}, effort{};
  std::vector<rc::LoanedStateInterface> state;
  std::vector<rc::LoanedCommandInterface> command;
  for (int h = 0; h < n; ++h) {
    const std::string joint(arm6::kJointNames[n - 1 - h]);
    state.emplace_back(joint, "position", &position[h]);
    state.emplace_back(joint, "velocity", &velocity[h]);
    command.emplace_back(joint, "effort", &effort[h]);
  }
  std::vector<std::string> joints(arm6::kJointNames.begin(), arm6::kJointNames.end());
  std::swap(joints.front(), joints.back());
  BondcController controller(joints);
  controller.assign_interfaces(std::move(command), std::move(state));
  if (controller.on_activate() != rc::CallbackReturn::SUCCESS) return 1;

  // The arm starts 0.1 rad from q0 in joint 2; the spring pulls it back.
  Vector start = Eigen::Map<const Vector>(Controller::kQ0.data());
  start[1] += 0.1;
  stand_in::Arm<n> arm({&arm6::mass_matrix, &arm6::coriolis_torques, &arm6::gravity_torques}, start);
  return stand_in::run_stand_in("ros2_control_update", arm, Controller::kTorqueLimits, 1000, 800, 0.001,
                                [&](int k, const Vector& q, const Vector& qd, Vector& tau) {
                                  for (int i = 0; i < n; ++i) {
                                    position[n - 1 - i] = q[i];
                                    velocity[n - 1 - i] = qd[i];
                                  }
                                  const rc::return_type result = controller.update({0.001 * k}, {0.001});
                                  for (int i = 0; i < n; ++i) tau[i] = effort[n - 1 - i];
                                  const bool faulted = result == rc::return_type::ERROR;
                                  return stand_in::Outcome{faulted, false, controller.telemetry().storage};
                                });
}
