// Debug output from the control loop.
#include <cstdio>

void outputs(const double* tau, int n) {
  for (int i = 0; i < n; ++i) std::printf("tau[%d] = %f\n", i, tau[i]);
}
