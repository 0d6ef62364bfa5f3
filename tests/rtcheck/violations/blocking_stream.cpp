// Logging to a file and to the console from the control loop.
#include <fstream>
#include <iostream>

struct Controller {
  void step(double tau) {
    std::ofstream log("torques.csv", std::ios::app);
    log << tau << '\n';
    std::cout << "tau = " << tau << std::endl;
  }
};
