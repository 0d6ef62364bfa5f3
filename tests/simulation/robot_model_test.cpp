// Robots in bond graphs (models/bondgraphs/robots/), compiled by bondc at
// build time: a frame port's flow is the frame's body twist, and
// reparametrising a joint's coordinate changes the state, not the motion.

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "bondc/spatial/exp_log.h"
#include "iiwa_frame_probe.h"
#include "planar_3r_swing.h"
#include "planar_3r_swing_slider.h"
#include "robots/iiwa14.h"
#include "simulated_rows.h"

namespace bondc {
namespace {

// The simulator's rows (t, the states, ..., H) at rtol 1e-12.
std::vector<std::vector<double>> simulate_rows(const bondc_model_abi& model, double t_end, double dt) {
  simulate::SimulationOptions options;
  options.t_end = t_end;
  options.dt_out = dt;
  options.rtol = 1e-12;
  options.atol = 1e-13;
  std::string error;
  auto rows = testing::simulated_rows(model, options, error);
  EXPECT_EQ(error, "");
  return rows;
}

// The probe's flow at a state (q, p) is -J_b q' of the offset frame (the bond
// points from the frame into the probe, and a source's flow is counted in the
// direction in which it supplies power): against
// the twist log(H(q)^-1 H(q + h q')) / h of the frame's pose by central
// differences (H from the checked-in iiwa header and the offset); with
// |q'| <= 1.5 rad/s the truncation error at h = 1e-6 is about 1e-12 and
// rounding about 1e-10.
TEST(RobotFrames, FramePortFlowIsTheBodyTwist) {
  namespace iiwa = bondc::robots::iiwa14;
  using Model = bondc::models::iiwa_frame_probe;
  spatial::SE3 offset;
  offset.R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
              Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                 .toRotationMatrix();
  offset.p = {0.01, -0.02, 0.1};
  const auto pose = [&](const iiwa::Vector& q) { return iiwa::link_poses(q)[7] * offset; };  // iiwa_link_7
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  Model m;
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    iiwa::Vector q, qd;
    for (int i = 0; i < 7; ++i) {
      q[i] = angle(rng);
      qd[i] = angle(rng);
    }
    Model::State x;
    x << q, iiwa::mass_matrix(q) * qd;  // p = M(q) q
    Model::Output y, effort, flow;
    m.port_variables(0.0, x, Model::Input(), effort, flow);
    constexpr double h = 1e-6;
    const spatial::Twist fd = spatial::log_se3(pose(q - h * qd).inverse() * pose(q + h * qd));
    const Eigen::Matrix<double, 6, 1> twist = fd.vector() / (2 * h);
    worst = std::max(worst, (flow.head<6>() + twist).cwiseAbs().maxCoeff() / std::max(1.0, twist.norm()));
  }
  std::printf("max |frame port flow + finite-difference body twist| = %.3e (relative to max(1, |V|))\n", worst);
  EXPECT_LE(worst, 1e-7);
}

// theta_2 = asin(s / l): the slider model's (theta_1, s, theta_3) must map to
// the plain model's angles at every output time, and both energies agree.
// Both run at rtol 1e-12; 1e-8 rad leaves the integration error of a 2 s
// swing (the arm turns by several rad) four orders of room.
TEST(RobotCoordinates, ReparametrisedJointGivesTheSameMotion) {
  const auto plain = simulate_rows(*bondc_model_planar_3r_swing(), 2.0, 0.01);
  const auto slider = simulate_rows(*bondc_model_planar_3r_swing_slider(), 2.0, 0.01);
  ASSERT_EQ(plain.size(), slider.size());
  const double l = bondc_model_planar_3r_swing_slider()->param_defaults[0];
  constexpr std::size_t kH = 1 + 6;  // t, 3 q, 3 p, then H
  double worst = 0.0, worst_H = 0.0, motion = 0.0;
  for (std::size_t k = 0; k < plain.size(); ++k) {
    const double theta2 = std::asin(slider[k][2] / l);
    worst = std::max({worst, std::fabs(plain[k][1] - slider[k][1]), std::fabs(plain[k][2] - theta2),
                      std::fabs(plain[k][3] - slider[k][3])});
    worst_H = std::max(worst_H, std::fabs(plain[k][kH] - slider[k][kH]));
    motion = std::max(motion, std::fabs(plain[k][1] - plain[0][1]));
  }
  std::printf("max angle difference %.3e rad, energy difference %.3e J, joint 1 travel %.3f rad\n", worst, worst_H,
              motion);
  EXPECT_GT(motion, 1.0);  // the arm does swing
  EXPECT_LE(worst, 1e-8);
  EXPECT_LE(worst_H, 1e-8);
}

// The momenta differ: p_s = Phi M Phi s' is not p_theta = M theta'.
TEST(RobotCoordinates, TheStateIsInTheNewCoordinates) {
  const bondc_model_abi& slider = *bondc_model_planar_3r_swing_slider();
  EXPECT_STREQ(slider.state_units[1], "m");
  EXPECT_DOUBLE_EQ(slider.initial_state[1], 0.4);
}

}  // namespace
}  // namespace bondc
