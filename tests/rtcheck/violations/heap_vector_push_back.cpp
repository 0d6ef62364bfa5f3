// A log that grows in the control loop: push_back reallocates (and can throw).
#include <vector>

struct Logger {
  std::vector<double> samples;
  void record(double x) { samples.push_back(x); }
};

struct Controller {
  Logger log;
  void step(double x) {
    log.record(x);
    // Indexing a preallocated vector is fine.
    log.samples[0] = x;
  }
};

void tick(Controller& c) { c.step(0.1); }
