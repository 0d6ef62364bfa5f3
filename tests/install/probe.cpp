// The install test's program: the generated plant's x' and the generated
// controllers' torques at a fixed state, printed to full precision: two
// controllers of the iiwa (one robot header and source for both) and one of
// a 6-joint arm (kernels generated for 6 joints). Built
// twice, in the tree and against an installed bondc (CMakeLists.txt), and
// the two outputs must be identical (run_install_test.cmake).
#include <cstdio>

#include "arm6_hold.h"
#include "arm_gravity.h"
#include "arm_hold.h"
#include "oscillator.h"

namespace {

template <class Controller>
void print_torque(const char* name, const typename Controller::Vector& q, const typename Controller::Vector& qd) {
  Controller controller;
  typename Controller::Vector tau;
  controller.step(0.0, q, qd, tau);
  std::printf("\n%s tau:", name);
  for (int i = 0; i < tau.size(); ++i) std::printf(" %.17g", tau[i]);
}

}  // namespace

int main() {
  using Oscillator = bondc::models::Oscillator;
  const Oscillator plant;
  Oscillator::Input u;
  u << 1.5;
  Oscillator::State xdot;
  plant.derivatives(0.0, Oscillator::initial_state(), u, xdot);
  std::printf("oscillator xdot:");
  for (int i = 0; i < xdot.size(); ++i) std::printf(" %.17g", xdot[i]);

  Eigen::Matrix<double, 7, 1> q, qd;
  q << 0.1, 0.6, -0.1, -1.1, 0.2, 0.9, -0.3;
  qd << 0.05, -0.1, 0.2, 0.0, -0.3, 0.1, 0.4;
  print_torque<bondc::controllers::ArmHold>("arm_hold", q, qd);
  print_torque<bondc::controllers::ArmGravity>("arm_gravity", q, qd);
  print_torque<bondc::controllers::Arm6Hold>("arm6_hold", q.head<6>(), qd.head<6>());
  std::printf("\n");
  return 0;
}
