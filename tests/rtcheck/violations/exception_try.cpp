// Error handling with try/catch in the control loop.
#include <cmath>

double filter(double x) noexcept;

double derivatives(double x) {
  try {
    return filter(x);
  } catch (...) {
    return 0.0;
  }
}

double filter(double x) noexcept { return std::sqrt(x); }
