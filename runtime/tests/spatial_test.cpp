// Properties of the spatial algebra, checked against independent
// constructions (Eigen's AngleAxis and Quaternion, the 4x4 matrix exponential).

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "bondc/spatial.h"

namespace bondc::spatial {
namespace {

// Rounding-level agreement for O(1) quantities built from a few dozen
// operations.
constexpr double kTight = 1e-12;
// The same for products of quantities of magnitude ~10 (translations of 2 m,
// wrenches of 5 N).
constexpr double kScaled = 1e-11;

class Random {
 public:
  Eigen::Vector3d vector(double scale) {
    return Eigen::Vector3d(u_(rng_), u_(rng_), u_(rng_)) * scale;
  }
  SE3 transform() {
    const Eigen::Vector3d axis = vector(1.0).normalized();
    return SE3{Eigen::AngleAxisd(3.0 * u_(rng_), axis).toRotationMatrix(), vector(2.0)};
  }

 private:
  std::mt19937_64 rng_{1234u};
  std::uniform_real_distribution<double> u_{-1.0, 1.0};
};

Eigen::Matrix4d twist_matrix(const Twist& xi) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<3, 3>() = skew(xi.w);
  m.topRightCorner<3, 1>() = xi.v;
  return m;
}

TEST(Skew, CrossProductAndInverse) {
  Random r;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d a = r.vector(3.0), b = r.vector(3.0);
    EXPECT_LE((skew(a) * b - a.cross(b)).norm(), kTight);
    EXPECT_EQ(unskew(skew(a)), a);
  }
}

TEST(SE3, CompositionInverseAndAction) {
  Random r;
  for (int k = 0; k < 100; ++k) {
    const SE3 a = r.transform(), b = r.transform();
    const Eigen::Vector3d x = r.vector(1.0);
    EXPECT_LE(((a * b).homogeneous() - a.homogeneous() * b.homogeneous()).norm(), kTight);
    EXPECT_LE(((a * a.inverse()).homogeneous() - Eigen::Matrix4d::Identity()).norm(), kTight);
    EXPECT_LE(((a.homogeneous() * x.homogeneous()).head<3>() - a.act(x)).norm(), kTight);
  }
}

// eq. 3.4: Ad(H) maps body to spatial twists, xi_hat_a = H xi_hat_b H^-1.
TEST(Adjoint, ConjugatesTwistMatrices) {
  Random r;
  for (int k = 0; k < 100; ++k) {
    const SE3 H = r.transform();
    const Twist xi{r.vector(1.0), r.vector(1.0)};
    const Twist mapped = Twist::from_vector(adjoint(H) * xi.vector());
    const Eigen::Matrix4d expected =
        H.homogeneous() * twist_matrix(xi) * H.inverse().homogeneous();
    EXPECT_LE((twist_matrix(mapped) - expected).norm(), kTight);
    EXPECT_LE((adjoint_apply(H, xi).vector() - mapped.vector()).norm(), kTight);
    EXPECT_LE((adjoint_inverse(H) * adjoint(H) - Matrix6::Identity()).norm(), kTight);
    EXPECT_LE((adjoint_inverse(H) - adjoint(H.inverse())).norm(), kTight);
    EXPECT_LE((adjoint_inverse_apply(H, mapped).vector() - xi.vector()).norm(), kTight);
    const SE3 G = r.transform();
    EXPECT_LE((adjoint(H * G) - adjoint(H) * adjoint(G)).norm(), kScaled);
  }
}

// Wrench transforms keep the power F . xi invariant.
TEST(Adjoint, WrenchTransformPreservesPower) {
  Random r;
  for (int k = 0; k < 100; ++k) {
    const SE3 a_H_b = r.transform();
    const Twist b_xi{r.vector(1.0), r.vector(1.0)};
    const Wrench a_F{r.vector(5.0), r.vector(5.0)};
    const Twist a_xi = adjoint_apply(a_H_b, b_xi);
    const Wrench b_F = adjoint_transpose_apply(a_H_b, a_F);
    EXPECT_NEAR(a_F.power(a_xi), b_F.power(b_xi), kScaled);
    EXPECT_LE((adjoint_inverse_transpose_apply(a_H_b, b_F).vector() - a_F.vector()).norm(), kScaled);
    EXPECT_LE((b_F.vector() - adjoint(a_H_b).transpose() * a_F.vector()).norm(), kScaled);
  }
}

TEST(UnitQuaternion, MatchesEigenIncludingHalfTurns) {
  Random r;
  for (const double angle : {0.0, 1e-9, 0.3, 2.0, M_PI - 1e-9, M_PI}) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d axis = r.vector(1.0).normalized();
      const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      const UnitQuaternion q = quaternion_from_rotation(R);
      EXPECT_GE(q.w, 0.0);
      EXPECT_NEAR(q.w * q.w + q.xyz.squaredNorm(), 1.0, kTight);
      EXPECT_LE((q.matrix() - R).norm(), kTight);
      const Eigen::Quaterniond e(Eigen::AngleAxisd(angle, axis));
      const double sign = e.w() < 0.0 ? -1.0 : 1.0;
      // At exactly pi both signs are valid (w = 0).
      if (angle < M_PI) {
        EXPECT_LE((q.xyz - sign * e.vec()).norm(), kTight);
      }
    }
  }
}

TEST(ExpLog, SO3RoundTripAndRodrigues) {
  Random r;
  for (const double angle : {0.0, 1e-7, 1e-4, 1e-2, 0.7, 2.5, M_PI - 1e-6}) {
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d w = r.vector(1.0).normalized() * angle;
      const Eigen::Matrix3d R = exp_so3(w);
      const Eigen::Matrix3d expected =
          angle == 0.0 ? Eigen::Matrix3d::Identity()
                       : Eigen::AngleAxisd(angle, w.normalized()).toRotationMatrix();
      EXPECT_LE((R - expected).norm(), kTight);
      EXPECT_LE((log_so3(R) - w).norm(), kTight);
    }
  }
}

// exp_se3 against the 4x4 matrix exponential of the twist matrix, and log as
// its inverse, across the small-angle series and the closed forms.
TEST(ExpLog, SE3MatchesMatrixExponential) {
  Random r;
  for (const double angle : {0.0, 1e-6, 5e-3, 2e-2, 1.0, 3.0}) {
    for (int k = 0; k < 20; ++k) {
      const Twist xi{r.vector(1.0), angle == 0.0 ? Eigen::Vector3d::Zero()
                                                 : Eigen::Vector3d(r.vector(1.0).normalized() * angle)};
      const SE3 H = exp_se3(xi);
      const Eigen::Matrix4d expected = twist_matrix(xi).exp();
      EXPECT_LE((H.homogeneous() - expected).norm(), kTight);
      EXPECT_LE((log_se3(H).vector() - xi.vector()).norm(), kScaled);
    }
  }
}

}  // namespace
}  // namespace bondc::spatial
