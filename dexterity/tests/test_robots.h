#pragma once
// Shared helpers of the dexterity tests: the bundled robots loaded from URDF
// and the planar 3R configuration of appendix A.2.

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "bondc/robot/urdf_loader.h"

namespace bondc::dexterity::test {

// Loads a bundled URDF (paths relative to the source root, the tests' working
// directory); fails the test when it does not load.
inline robot::RobotModel load(const std::string& path) {
  robot::UrdfLoadResult r = robot::load_urdf(path);
  EXPECT_TRUE(r) << r.error;
  return r ? *r.model : robot::RobotModel{};
}

// The text of a bundled file (paths relative to the source root).
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// theta = (pi/9, pi/4, pi/3) of appendix A.2, joint coordinate set 1.
inline Eigen::VectorXd appendix_a2_configuration() {
  Eigen::VectorXd q(3);
  q << std::numbers::pi / 9.0, std::numbers::pi / 4.0, std::numbers::pi / 3.0;
  return q;
}

// max |a - b| over max |b|, as in validation/tests/robots.h.
template <class A, class B>
double relative_difference(const A& a, const B& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  const double diff = (a - b).cwiseAbs().maxCoeff();
  return scale > 0.0 ? diff / scale : diff;
}

}  // namespace bondc::dexterity::test
