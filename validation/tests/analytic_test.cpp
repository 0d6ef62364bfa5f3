// The generated planar robots against textbook closed forms (Murray-Li-Sastry
// ch. 4, Spong ch. 7), independent of both the generator and Simbody.

#include <cmath>

#include <gtest/gtest.h>

#include "robots.h"

namespace bondc::test {
namespace {

namespace r3 = bondc::robots::planar_3r;
namespace r2 = bondc::robots::planar_2link;

// The acceptance threshold for generated dynamics.
constexpr double kTolerance = 1e-10;

// Planar 3R of appendix A.2: l = 1 m, centre of mass at 0.5 m, m = 1 kg,
// I = 1 kg m^2 about the centre of mass (axis z), moving in the x-y plane.
constexpr double kL = 1.0, kLc = 0.5, kM = 1.0, kI = 1.0;

// Hybrid Jacobian of the point at distance `reach` along link `k` (0-based):
// v = sum over joints i <= k of z x (p - p_i), w = z for those joints.
Eigen::Matrix<double, 6, 3> planar_jacobian(const r3::Vector& q, int k, double reach) {
  Eigen::Matrix<double, 6, 3> J = Eigen::Matrix<double, 6, 3>::Zero();
  double angle[3] = {q[0], q[0] + q[1], q[0] + q[1] + q[2]};
  Eigen::Vector2d joint[3];
  joint[0].setZero();
  for (int i = 1; i < 3; ++i) {
    joint[i] = joint[i - 1] + kL * Eigen::Vector2d(std::cos(angle[i - 1]), std::sin(angle[i - 1]));
  }
  const Eigen::Vector2d p = joint[k] + reach * Eigen::Vector2d(std::cos(angle[k]), std::sin(angle[k]));
  for (int i = 0; i <= k; ++i) {
    const Eigen::Vector2d d = p - joint[i];
    J(0, i) = -d.y();
    J(1, i) = d.x();
    J(5, i) = 1.0;
  }
  return J;
}

TEST(PlanarThreeR, TipJacobianAtJointSetOneOfAppendixA2) {
  r3::Vector q;
  q << M_PI / 9.0, M_PI / 4.0, M_PI / 3.0;
  EXPECT_LE((r3::hybrid_jacobian_tip(q) - planar_jacobian(q, 2, kL)).cwiseAbs().maxCoeff(), kTolerance);
}

// M(q) = sum_k m_k Jv_k^T Jv_k + I_k Jw_k^T Jw_k over the centres of mass.
TEST(PlanarThreeR, MassMatrixClosedForm) {
  Sampler<Planar3R> sampler(11u);
  for (int n = 0; n < 200; ++n) {
    const r3::Vector q = sampler.configuration();
    r3::Matrix M = r3::Matrix::Zero();
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix<double, 6, 3> J = planar_jacobian(q, k, kLc);
      M += kM * J.topRows<3>().transpose() * J.topRows<3>() +
           kI * J.bottomRows<3>().transpose() * J.bottomRows<3>();
    }
    EXPECT_LE(relative_error(r3::mass_matrix(q), M), kTolerance);
    // Gravity along -z is normal to the plane of motion.
    EXPECT_EQ(r3::gravity_torques(q), r3::Vector::Zero());
  }
}

// planar_2link in the x-z plane, joints about +y (a positive angle turns x
// towards -z). Link 1: l1 = 0.5 m, lc1 = 0.25 m, 2 kg, I1 = 2 * 0.5^2 / 12.
// Link 2 with the merged tool: m2 = 1.8 kg, lc2 = (1.5 * 0.2 + 0.3 * 0.42) /
// 1.8, I2 by the parallel-axis theorem. Spong's two-link formulas:
//   M11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2)
//   M12 = I2 + m2 (lc2^2 + l1 lc2 cos q2),  M22 = I2 + m2 lc2^2
//   g1 = -g (m1 lc1 + m2 l1) cos q1 - g m2 lc2 cos(q1 + q2),
//   g2 = -g m2 lc2 cos(q1 + q2)  (heights decrease as the angles grow).
TEST(PlanarTwoLink, MassMatrixAndGravityClosedForm) {
  constexpr double g = 9.81, l1 = 0.5, lc1 = 0.25, m1 = 2.0, I1 = 2.0 * 0.5 * 0.5 / 12.0;
  const double m2 = 1.8;
  const double lc2 = (1.5 * 0.2 + 0.3 * 0.42) / 1.8;
  const double I2 = 0.02 + 1.5 * (lc2 - 0.2) * (lc2 - 0.2) + 1e-4 + 0.3 * (0.42 - lc2) * (0.42 - lc2);
  Sampler<Planar2Link> sampler(12u);
  for (int n = 0; n < 200; ++n) {
    const r2::Vector q = sampler.configuration();
    const double c2 = std::cos(q[1]);
    r2::Matrix M;
    M(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
    M(0, 1) = M(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    M(1, 1) = I2 + m2 * lc2 * lc2;
    r2::Vector grav;
    grav[0] = -g * (m1 * lc1 + m2 * l1) * std::cos(q[0]) - g * m2 * lc2 * std::cos(q[0] + q[1]);
    grav[1] = -g * m2 * lc2 * std::cos(q[0] + q[1]);
    EXPECT_LE(relative_error(r2::mass_matrix(q), M), kTolerance);
    EXPECT_LE(relative_error(r2::gravity_torques(q), grav), kTolerance);
    // Tool frame 0.4 m along the forearm, base 0.1 m above the world origin.
    const Eigen::Vector3d tip(l1 * std::cos(q[0]) + 0.4 * std::cos(q[0] + q[1]), 0.0,
                              0.1 - l1 * std::sin(q[0]) - 0.4 * std::sin(q[0] + q[1]));
    EXPECT_LE((r2::pose_tool(q).p - tip).cwiseAbs().maxCoeff(), kTolerance);
  }
}

}  // namespace
}  // namespace bondc::test
