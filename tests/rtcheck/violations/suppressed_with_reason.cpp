// A finding silenced with a reason: reported as suppressed, exit 0.
#include <vector>

struct Buffer {
  std::vector<double> data;
  void step(double x) {
    // rtcheck: allow(heap, exception) reason: reserve() in the constructor keeps push_back from reallocating
    data.push_back(x);
  }
};
