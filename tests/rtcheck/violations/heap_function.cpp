// A callback stored in a std::function: the lambda captures more than the
// function's small buffer holds, so it is copied to the heap.
#include <functional>

struct Limits {
  double lower, upper, margin;
};

struct Controller {
  std::function<double(double)> clamp;
  void step(const Limits& l) {
    clamp = [l](double x) { return x < l.lower + l.margin ? l.lower + l.margin : (x > l.upper ? l.upper : x); };
  }
};
