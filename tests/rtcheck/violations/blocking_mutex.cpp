// Sharing the setpoint with a non-real-time thread through a mutex.
#include <mutex>

struct Setpoint {
  std::mutex lock;
  double value = 0.0;
};

double step(Setpoint& s) {
  std::lock_guard<std::mutex> guard(s.lock);
  return s.value;
}
