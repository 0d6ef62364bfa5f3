// The dynamic decoupling's modulus Lambda Lambda_d^-1 (sec. 3.5) on the iiwa
// at random configurations, against the Moore-Penrose inverse of a complete
// orthogonal decomposition, and what it is for: the task moves as a body of
// inertia Lambda_d on its spring and damper.

#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/dynamic_decoupling.h"
#include "measured.h"
#include "random_inputs.h"
#include "textbook.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Jac = Eigen::Matrix<double, 6, iiwa::kDof>;

Matrix6 mobility(const Jac& J, const iiwa::Vector& q) { return J * iiwa_mass_matrix_inverse(q) * J.transpose(); }

// A three-row task takes the Moore-Penrose inverse of its block, also where
// the block is singular: the origin of iiwa_link_4 lies on the axes of
// joints 3 and 4, so its translation has rank 2 at every configuration.
TEST(DynamicDecoupling, ThreeRowTaskIsTheMoorePenroseInverseOverTheTaskMass) {
  Random rnd(41u);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    for (const Jac& J : {iiwa::body_jacobian_iiwa_link_ee(q), iiwa::body_jacobian_iiwa_link_4(q)}) {
      const Matrix6 A = mobility(J, q);
      const double m = rnd.uniform(0.5, 5.0), I = rnd.uniform(0.05, 2.0);
      for (TaskRows rows : {TaskRows::kTranslation, TaskRows::kRotation}) {
        const int first = rows == TaskRows::kTranslation ? 0 : 3;
        Flags flags;
        const Matrix6 modulus = decoupling_modulus(A, rows, m, I, flags);
        const Eigen::MatrixXd pinv = cod_pseudo_inverse(A.block<3, 3>(first, first));
        const Eigen::MatrixXd expected = pinv / (first == 0 ? m : I);
        worst = std::max(worst, (modulus.block<3, 3>(first, first) - expected).norm() / expected.norm());
        Matrix6 outside = modulus;
        outside.block<3, 3>(first, first).setZero();
        EXPECT_EQ(outside.norm(), 0.0);
      }
    }
  }
  EXPECT_LT(worst, 1e-8);
  record("worst_relative_difference_to_cod_pseudo_inverse", worst);
}

// The point of the decoupling: the frame's acceleration from the decoupled
// wrench is Lambda^-1 Lambda Lambda_d^-1 F = Lambda_d^-1 F, for the full
// six-row flange task (rank 6 away from singularities).
TEST(DynamicDecoupling, TaskAcceleratesAsItsTaskInertia) {
  Random rnd(42u);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const Matrix6 A = mobility(iiwa::body_jacobian_iiwa_link_ee(q), q);
    const double m = rnd.uniform(0.5, 5.0), I = rnd.uniform(0.05, 2.0);
    Flags flags;
    const Matrix6 modulus = decoupling_modulus(A, TaskRows::kBoth, m, I, flags);
    if (flags.has(Flag::kSingular)) continue;
    Eigen::Matrix<double, 6, 1> F = rnd.matrix<6, 1>(100.0), expected = F;
    expected.head<3>() /= m;
    expected.tail<3>() /= I;
    worst = std::max(worst, (A * modulus * F - expected).norm() / expected.norm());
  }
  EXPECT_LT(worst, 1e-8);
  record("worst_relative_acceleration_difference", worst);
}

// A wrench along a direction the task cannot move is dropped, as J^T drops
// it from the plain task torque: the elbow's immobile direction.
TEST(DynamicDecoupling, WrenchAlongAnImmobileDirectionGivesNoTorque) {
  Random rnd(43u);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const Jac J = iiwa::body_jacobian_iiwa_link_4(q);
    const Matrix6 A = mobility(J, q);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A.topLeftCorner<3, 3>());
    Eigen::Matrix<double, 6, 1> F = Eigen::Matrix<double, 6, 1>::Zero();
    F.head<3>() = 100.0 * eig.eigenvectors().col(0);  // the immobile direction
    Flags flags;
    const Matrix6 modulus = decoupling_modulus(A, TaskRows::kTranslation, 1.0, 1.0, flags);
    EXPECT_TRUE(flags.has(Flag::kSingular));
    worst = std::max(worst, (J.transpose() * (modulus * F)).norm() / F.norm());
  }
  EXPECT_LT(worst, 1e-9);
  record("worst_torque_per_newton_along_the_immobile_direction", worst);
}

TEST(DynamicDecoupling, InvalidTaskInertiaOrMobilityGivesNoWrenchAndTheFlag) {
  const iiwa::Vector q = iiwa::Vector::Zero();
  const Matrix6 A = mobility(iiwa::body_jacobian_iiwa_link_ee(q), q);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (auto [m, I] : {std::pair{0.0, 1.0}, std::pair{-1.0, 1.0}, std::pair{nan, 1.0}, std::pair{1.0, inf}}) {
    Flags flags;
    EXPECT_EQ(decoupling_modulus(A, TaskRows::kBoth, m, I, flags).norm(), 0.0);
    EXPECT_TRUE(flags.has(Flag::kNonFiniteInput));
  }
  Matrix6 bad = A;
  bad(1, 2) = nan;
  Flags flags;
  EXPECT_EQ(decoupling_modulus(bad, TaskRows::kTranslation, 1.0, 1.0, flags).norm(), 0.0);
  EXPECT_TRUE(flags.has(Flag::kNonFiniteInput));
}

}  // namespace
}  // namespace bondc::control::test
