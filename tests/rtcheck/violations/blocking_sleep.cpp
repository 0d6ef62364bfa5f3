// Waiting for the next period inside the step function.
#include <chrono>
#include <thread>
#include <unistd.h>

void step() {
  std::this_thread::sleep_for(std::chrono::microseconds(100));
  usleep(10);
}
