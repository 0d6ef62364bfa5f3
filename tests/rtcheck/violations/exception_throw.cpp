// Input validation by exception in the control loop.
#include <cmath>
#include <stdexcept>

namespace {
void check_finite(double x) {
  if (!std::isfinite(x)) throw std::domain_error("torque is not finite");
}
}  // namespace

double step(double tau) {
  check_finite(tau);
  return tau;
}
