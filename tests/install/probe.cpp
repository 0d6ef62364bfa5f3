// The install test's program: the generated plant's x' and the generated
// controller's torque at a fixed state, printed to full precision. Built
// twice, in the tree and against an installed bondc (CMakeLists.txt), and
// the two outputs must be identical (run_install_test.cmake).
#include <cstdio>

#include "arm_hold.h"
#include "oscillator.h"

int main() {
  using Oscillator = bondc::models::Oscillator;
  const Oscillator plant;
  Oscillator::Input u;
  u << 1.5;
  Oscillator::State xdot;
  plant.derivatives(0.0, Oscillator::initial_state(), u, xdot);
  std::printf("oscillator xdot:");
  for (int i = 0; i < xdot.size(); ++i) std::printf(" %.17g", xdot[i]);

  bondc::controllers::ArmHold controller;
  bondc::controllers::ArmHold::Vector q, qd, tau;
  q << 0.1, 0.6, -0.1, -1.1, 0.2, 0.9, -0.3;
  qd << 0.05, -0.1, 0.2, 0.0, -0.3, 0.1, 0.4;
  controller.step(0.0, q, qd, tau);
  std::printf("\narm_hold tau:");
  for (int i = 0; i < tau.size(); ++i) std::printf(" %.17g", tau[i]);
  std::printf("\n");
  return 0;
}
