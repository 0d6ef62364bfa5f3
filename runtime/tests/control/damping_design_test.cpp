// Damping design (sec. 3.4.3): eq. (3.34) against a direct evaluation with
// matrix square roots by the Denman-Beavers iteration (textbook.h, not the
// eigen-decomposition the kernel uses), semi-definiteness, critical
// damping in one degree of freedom, and the nullspace completion of eqs.
// (3.36)-(3.40) against a projector onto the common nullspace of the tasks.

#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/cartesian_damping.h"
#include "bondc/control/joint_damping.h"
#include "measured.h"
#include "random_inputs.h"
#include "textbook.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;

// Eq. (3.34) with dynamic-size matrices: Lambda = (block)^-1, principal
// square roots by the Denman-Beavers iteration.
Eigen::MatrixXd direct_damping(const Eigen::Matrix3d& lambda_inv_block, const Eigen::Matrix3d& K,
                               const Eigen::Vector3d& zeta) {
  const Eigen::MatrixXd L = lu_inverse(lambda_inv_block);
  const Eigen::MatrixXd sL = principal_sqrt(L);
  const Eigen::MatrixXd sK = principal_sqrt(K);
  const Eigen::MatrixXd D = Eigen::MatrixXd(zeta.asDiagonal());
  return sL * D * sK + sK * D * sL;
}

// Eq. (3.34) with zeta = 0.8 for a singular K (the iteration needs a
// nonsingular argument): sqrt(K) from K's eigen-decomposition.
Eigen::MatrixXd direct_damping_psd_K(const Eigen::Matrix3d& lambda_inv_block, const Eigen::Matrix3d& K) {
  const Eigen::MatrixXd sL = principal_sqrt(lu_inverse(lambda_inv_block));
  const SymmetricEigen e = symmetric_eigen(K);
  const Eigen::MatrixXd sK = e.vectors * e.values.cwiseMax(0.0).cwiseSqrt().asDiagonal() * e.vectors.transpose();
  return 0.8 * (sL * sK + sK * sL);
}

// Mobilities between 1/20 and 2 per kg (task masses 0.5 to 20 kg, below the
// 100 kg cap) and stiffnesses 10 to 3000 N/m: eq. (3.34) applies unclamped.
TEST(DampingDesign, MatchesDirectEvaluationWhereSemiDefinite) {
  Random rnd(21u);
  double worst = 0.0;
  int compared = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Matrix3d Li = rnd.spd<3>(0.05, 2.0);
    const Eigen::Matrix3d K = rnd.spd<3>(10.0, 3000.0);
    const Eigen::Vector3d zeta(rnd.uniform(0.1, 1.0), rnd.uniform(0.1, 1.0), rnd.uniform(0.1, 1.0));
    const Eigen::MatrixXd direct = direct_damping(Li, K, zeta);
    const DampingBlock got = damping_block(Li, K, zeta, 100.0);
    EXPECT_FALSE(got.flags.has(Flag::kClamped));
    // Symmetric to rounding, whatever the inputs.
    EXPECT_LT((got.B - got.B.transpose()).norm(), 1e-12 * got.B.norm());
    if (min_eigenvalue(direct) > 1e-9 * direct.norm()) {
      EXPECT_FALSE(got.flags.has(Flag::kIndefinite));
      worst = std::max(worst, (got.B - direct).norm() / direct.norm());
      ++compared;
    }
  }
  // Inverse and square roots of matrices with condition numbers up to 40
  // (Lambda^-1) and 300 (K): the error grows like eps times the condition
  // number, ~1e-14 at worst (measured: ~5e-15).
  EXPECT_LT(worst, 1e-13);
  EXPECT_GT(compared, 900);
  record("worst_relative_damping_error", worst);
  record("compared_cases", compared);
}

// A decomposition passed in (a shaped spring's scaling reference) gives the
// same damper as the one damping_block() computes; a non-finite one is not
// used.
TEST(DampingDesign, GivenDecompositionOfTheBlockGivesTheSameDamper) {
  Random rnd(23u);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d Li = rnd.spd<3>(0.05, 2.0);
    const Eigen::Matrix3d K = rnd.spd<3>(10.0, 3000.0);
    const Eigen::Vector3d zeta = Eigen::Vector3d::Constant(0.8);
    const linalg::SymmetricEigen3 eig = linalg::symmetric_eigen3(0.5 * (Li + Li.transpose()));
    const DampingBlock own = damping_block(Li, K, zeta, 100.0);
    const DampingBlock given = damping_block(Li, K, zeta, 100.0, &eig);
    EXPECT_EQ(given.B, own.B);
    EXPECT_EQ(given.lambda, own.lambda);
    EXPECT_EQ(given.flags.bits(), own.flags.bits());
    const linalg::SymmetricEigen3 not_finite = linalg::symmetric_eigen3(Eigen::Matrix3d::Constant(std::nan("")));
    EXPECT_EQ(damping_block(Li, K, zeta, 100.0, &not_finite).B, own.B);
  }
}

// B is symmetric positive semi-definite for every input, and positive
// definite when eq. (3.34) is (always for an isotropic K = k I, as in every
// experiment of the dissertation: then B = 2 sqrt(k) sqrt(Lambda) D_zeta for
// scalar zeta, a product of commuting positive definite matrices).
TEST(DampingDesign, SemiDefiniteAlwaysAndPositiveDefiniteForIsotropicStiffness) {
  Random rnd(22u);
  int indefinite = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    // Badly conditioned on purpose: mobilities over six decades.
    const Eigen::Matrix3d Li = rnd.spd<3>(1e-4, 1e2);
    const Eigen::Matrix3d K = rnd.spd<3>(1.0, 1e5);
    const double z = rnd.uniform(0.05, 1.0);
    const DampingBlock got = damping_block(Li, K, Eigen::Vector3d::Constant(z), 1e6);
    const double lo = min_eigenvalue(got.B);
    EXPECT_GE(lo, -1e-12 * got.B.norm());
    const double direct_lo = min_eigenvalue(direct_damping(Li, K, Eigen::Vector3d::Constant(z)));
    const double scale = got.B.norm();
    if (direct_lo < -1e-9 * scale) {
      EXPECT_TRUE(got.flags.has(Flag::kIndefinite));
      ++indefinite;
    } else if (direct_lo > 1e-9 * scale) {
      EXPECT_FALSE(got.flags.has(Flag::kIndefinite));
    }
    const double k = rnd.uniform(10.0, 3000.0);
    const DampingBlock iso = damping_block(Li, k * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(z), 1e6);
    EXPECT_FALSE(iso.flags.has(Flag::kIndefinite));
    EXPECT_GT(min_eigenvalue(iso.B), 0.0);
    const Eigen::MatrixXd closed = 2.0 * z * std::sqrt(k) * principal_sqrt(lu_inverse(Li));
    EXPECT_LT((iso.B - closed).norm(), 1e-9 * closed.norm());
  }
  // Eq. (3.34) is indefinite for some of these inputs: the kernel's clamp is
  // not dead code.
  EXPECT_GT(indefinite, 0);
  record("indefinite_cases_of_2000", indefinite);
}

// A hand-made case where eq. (3.34) is indefinite: Lambda and K anisotropic
// along axes 45 degrees apart in the x-y plane.
TEST(DampingDesign, IndefiniteCaseIsClampedToSemiDefinite) {
  const Eigen::Matrix3d Li = Eigen::Vector3d(1.0, 1e-4, 1.0).asDiagonal();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d K = R * Eigen::Vector3d(1e4, 1.0, 1e4).asDiagonal() * R.transpose();
  const Eigen::MatrixXd direct = direct_damping(Li, K, Eigen::Vector3d::Constant(1.0));
  ASSERT_LT(min_eigenvalue(direct), -1.0);
  const DampingBlock got = damping_block(Li, K, Eigen::Vector3d::Constant(1.0), 1e6);
  EXPECT_TRUE(got.flags.has(Flag::kIndefinite));
  EXPECT_GE(min_eigenvalue(got.B), -1e-12 * got.B.norm());
}

// A stiffness with a direction removed (gamma = 0 in eq. 3.24) that is not
// an eigenvector of Lambda makes eq. (3.34) indefinite: along u, u^T B u = 0
// while B u = sqrt(K) D sqrt(Lambda) u is not zero.
TEST(DampingDesign, RemovedStiffnessDirectionMakesEquation334Indefinite) {
  Random rnd(26u);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix3d Li = rnd.spd<3>(0.05, 2.0);
    const Eigen::Vector3d u = rnd.vector(1.0).normalized();
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - u * u.transpose();
    const Eigen::Matrix3d K = P * rnd.spd<3>(100.0, 1000.0) * P;
    ASSERT_LT(min_eigenvalue(direct_damping_psd_K(Li, K)), 0.0);
    EXPECT_TRUE(damping_block(Li, K, Eigen::Vector3d::Constant(0.8), 100.0).flags.has(Flag::kIndefinite));
  }
}

// Critical damping of one degree of freedom: a prismatic joint of mass m
// along x under a translational spring k along x, zeta = 1. The closed form
// is b = 2 sqrt(m k) (discriminant b^2 - 4 m k = 0); the same for a revolute
// joint of inertia I under a rotational spring, b = 2 sqrt(I k).
TEST(DampingDesign, CriticalDampingOfOneDegreeOfFreedom) {
  Random rnd(23u);
  for (int trial = 0; trial < 200; ++trial) {
    const double m = rnd.uniform(0.1, 50.0);
    const double k = rnd.uniform(1.0, 5000.0);
    Eigen::Matrix<double, 6, 1> J = Eigen::Matrix<double, 6, 1>::Zero();
    J[0] = 1.0;
    const Eigen::Matrix<double, 6, 6> lambda_inv = J * (1.0 / m) * J.transpose();
    const CartesianDamping d = cartesian_damping(lambda_inv, k * Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero(),
                                                 CartesianDampingParams{Eigen::Vector3d::Ones(), Eigen::Vector3d::Ones()});
    // y and z have no mobility: their inertia is capped (flagged).
    EXPECT_TRUE(d.flags.has(Flag::kClamped));
    Eigen::Matrix<double, 1, 1> b = Eigen::Matrix<double, 1, 1>::Zero();
    add_task_damping<1>(b, J.transpose(), d.B);
    EXPECT_NEAR(b(0, 0), 2.0 * std::sqrt(m * k), 1e-13 * b(0, 0));
    EXPECT_NEAR(b(0, 0) * b(0, 0) - 4.0 * m * k, 0.0, 1e-12 * 4.0 * m * k);

    Eigen::Matrix<double, 6, 1> Jr = Eigen::Matrix<double, 6, 1>::Zero();
    Jr[5] = 1.0;
    const double I = rnd.uniform(0.01, 5.0);
    const double zeta = rnd.uniform(0.1, 1.0);
    const CartesianDamping dr = cartesian_damping(Jr * (1.0 / I) * Jr.transpose(), Eigen::Matrix3d::Zero(),
                                                  k * Eigen::Matrix3d::Identity(),
                                                  CartesianDampingParams{Eigen::Vector3d::Ones(), Eigen::Vector3d::Constant(zeta)});
    Eigen::Matrix<double, 1, 1> br = Eigen::Matrix<double, 1, 1>::Zero();
    add_task_damping<1>(br, Jr.transpose(), dr.B);
    EXPECT_NEAR(br(0, 0), 2.0 * zeta * std::sqrt(I * k), 1e-13 * br(0, 0));
  }
}

TEST(DampingDesign, SingularValueCapAndNonFiniteInput) {
  // A block with no mobility along z: the cap is the inertia there.
  const Eigen::Matrix3d Li = Eigen::Vector3d(0.5, 0.25, 0.0).asDiagonal();
  const DampingBlock got = damping_block(Li, 100.0 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones(), 50.0);
  EXPECT_TRUE(got.flags.has(Flag::kClamped));
  EXPECT_NEAR(got.lambda(2, 2), 50.0, 1e-12);
  EXPECT_NEAR(got.B(2, 2), 2.0 * std::sqrt(50.0 * 100.0), 1e-10);
  Eigen::Matrix3d bad = Li;
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  const DampingBlock nan = damping_block(bad, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones(), 50.0);
  EXPECT_TRUE(nan.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(nan.B, Eigen::Matrix3d::Zero());
}

// The tasks of experiment 1 on the iiwa: flange translation and elbow
// (link 4) translation, plus flange rotation in some trials.
struct IiwaTasks {
  Eigen::Matrix<double, 6, iiwa::kDof> J_ee, J_elbow;
  iiwa::Matrix M_inv;
};

IiwaTasks iiwa_tasks(const iiwa::Vector& q) {
  IiwaTasks t;
  t.J_ee = iiwa::body_jacobian_iiwa_link_ee(q);
  t.J_elbow = iiwa_body_jacobian(q, 4);
  t.M_inv = iiwa_mass_matrix_inverse(q);
  return t;
}

TEST(JointDamping, BodyJacobianHelperMatchesGeneratedFlangeJacobian) {
  Random rnd(24u);
  for (int trial = 0; trial < 20; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    EXPECT_LT((iiwa_body_jacobian(q, 8) - iiwa::body_jacobian_iiwa_link_ee(q)).norm(), 1e-12);
  }
}

// Eq. (3.40) against B_q^su + beta_ns (I - P) with P the orthogonal
// projector onto the row space of the stacked damped task rows (from an SVD
// of the stack, not from B_q^su's eigen-decomposition), on the iiwa.
TEST(JointDamping, CompletionMatchesProjectorOntoCommonNullspace) {
  Random rnd(25u);
  double worst = 0.0, worst_task = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const IiwaTasks t = iiwa_tasks(q);
    const bool ee_rotation = trial % 2 == 1;
    const Eigen::Matrix3d K1 = 1500.0 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d K2 = 500.0 * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d K1r = ee_rotation ? Eigen::Matrix3d(60.0 * Eigen::Matrix3d::Identity())
                                            : Eigen::Matrix3d::Zero();
    const CartesianDamping d1 = cartesian_damping(t.J_ee * t.M_inv * t.J_ee.transpose(), K1, K1r);
    const CartesianDamping d2 = cartesian_damping(t.J_elbow * t.M_inv * t.J_elbow.transpose(), K2,
                                                  Eigen::Matrix3d::Zero());
    iiwa::Matrix Bsu = iiwa::Matrix::Zero();
    add_task_damping<iiwa::kDof>(Bsu, t.J_ee, d1.B);
    add_task_damping<iiwa::kDof>(Bsu, t.J_elbow, d2.B);
    const double beta_ns = 1.2;
    const JointDamping<iiwa::kDof> jd = complete_nullspace_damping<iiwa::kDof>(Bsu, beta_ns);
    // The damped rows: flange translation (and rotation), elbow translation.
    Eigen::MatrixXd stack(ee_rotation ? 9 : 6, iiwa::kDof);
    if (ee_rotation) {
      stack << t.J_ee, t.J_elbow.topRows<3>();
    } else {
      stack << t.J_ee.topRows<3>(), t.J_elbow.topRows<3>();
    }
    const Eigen::MatrixXd V = row_space_basis(stack);
    const int rank = static_cast<int>(V.cols());
    const Eigen::MatrixXd P = V * V.transpose();
    const Eigen::MatrixXd direct = Bsu + beta_ns * (Eigen::MatrixXd::Identity(iiwa::kDof, iiwa::kDof) - P);
    EXPECT_EQ(jd.nullspace_dimension, iiwa::kDof - rank);
    worst = std::max(worst, (jd.B_q - direct).norm() / direct.norm());
    // The added damping vanishes on every task's velocities: dB J^T = 0.
    const iiwa::Matrix dB = jd.B_q - Bsu;
    worst_task = std::max(worst_task, (dB * stack.transpose()).norm() / (Bsu.norm() * stack.norm()));
    // Symmetric positive definite.
    EXPECT_LT((jd.B_q - jd.B_q.transpose()).norm(), 1e-12 * jd.B_q.norm());
    EXPECT_GT(min_eigenvalue(jd.B_q), 0.0);
  }
  // Backward-stable eigen-decompositions and SVDs of 7x7 matrices: errors of
  // a few N eps relative to the norm (measured: ~1e-14).
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_task, 1e-12);
  record("worst_relative_completion_error", worst);
  record("worst_relative_task_leak", worst_task);
}

TEST(JointDamping, NoTaskGivesBetaNsEverywhereAndNonFiniteInputIsFlagged) {
  const JointDamping<7> none = complete_nullspace_damping<7>(iiwa::Matrix::Zero(), 0.5);
  EXPECT_EQ(none.nullspace_dimension, 7);
  EXPECT_LT((none.B_q - 0.5 * iiwa::Matrix::Identity()).norm(), 1e-15);
  iiwa::Matrix bad = iiwa::Matrix::Identity();
  bad(3, 3) = std::numeric_limits<double>::infinity();
  const JointDamping<7> nan = complete_nullspace_damping<7>(bad, 0.5);
  EXPECT_TRUE(nan.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(nan.B_q, 0.5 * iiwa::Matrix::Identity());
}

}  // namespace
}  // namespace bondc::control::test
