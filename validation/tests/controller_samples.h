#pragma once
// What the generated-controller tests share: the models' start
// configurations, random states near them, and the way measured errors are
// recorded.

#include <random>
#include <sstream>
#include <string>

#include <Eigen/Core>

#include "bondc/experiments/iiwa14_model.h"

namespace bondc::test {

using ControllerVector = experiments::Iiwa14Model::Vector;

// The models' q0 (table F.1 and F.2 in rad, as the .bg files write them).
/// The bundled controllers' gravity (world frame, m/s^2), the argument of
/// the shared robot code's gravity_torques().
inline Eigen::Vector3d model_gravity() { return {0.0, 0.0, -9.81}; }

inline ControllerVector line_q0() {
  return (ControllerVector() << -0.27576, 0.52360, 0.42289, -1.57935, 0.11310, -1.04720, 0.63670).finished();
}
inline ControllerVector circle_q0() {
  return (ControllerVector() << -0.27297, 0.92659, 0.42289, -1.55282, -0.17820, -1.20847, 0.76672).finished();
}

struct Sampler {
  std::mt19937_64 rng;
  explicit Sampler(unsigned seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  // A configuration near q0 (the experiments' workspace) and a velocity.
  ControllerVector near(const ControllerVector& q0, double spread) {
    ControllerVector q;
    for (int i = 0; i < 7; ++i) q[i] = q0[i] + uniform(-spread, spread);
    return q;
  }
  ControllerVector velocity() {
    ControllerVector qd;
    for (int i = 0; i < 7; ++i) qd[i] = uniform(-0.8, 0.8);
    return qd;
  }
};

inline std::string scientific(double v) {
  std::ostringstream os;
  os.precision(2);
  os << std::scientific << v;
  return os.str();
}

}  // namespace bondc::test
