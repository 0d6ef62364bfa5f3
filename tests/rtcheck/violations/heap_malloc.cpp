// C allocation in a free step function, reached through a helper.
#include <cstdlib>

namespace {
double* scratch(int n) { return static_cast<double*>(std::malloc(sizeof(double) * static_cast<unsigned>(n))); }
}  // namespace

void step(double* out) {
  double* tmp = scratch(4);
  out[0] = tmp[0];
  std::free(tmp);
}
