// Nullspace projection (eqs. 3.13-3.17, 3.42) and the task inertia it rests
// on, against textbook evaluations with dynamic-size inverses, on the iiwa
// at random and at singular configurations.

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/nullspace_projection.h"
#include "bondc/control/task_rows.h"
#include "measured.h"
#include "random_inputs.h"
#include "textbook.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;
using Jac = Eigen::Matrix<double, 6, iiwa::kDof>;

TEST(TaskInertia, InverseOfFullRankTensorAndUnitIndependence) {
  Random rnd(31u);
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const Jac J = iiwa::body_jacobian_iiwa_link_ee(q);
    const Eigen::Matrix<double, 6, 6> Li = J * iiwa_mass_matrix_inverse(q) * J.transpose();
    const TaskInertia<6> t = task_inertia<6>(Li);
    const Eigen::MatrixXd direct = lu_inverse(Li);
    if (t.rank == 6) {
      EXPECT_LT((t.lambda - direct).norm(), 1e-9 * direct.norm());
    }
    // Millimetres instead of metres: Lambda^-1 scales by S, Lambda by S^-1,
    // and the truncation decision does not change.
    Eigen::Matrix<double, 6, 1> s;
    s << 1e3, 1e3, 1e3, 1.0, 1.0, 1.0;
    const TaskInertia<6> mm = task_inertia<6>(Eigen::Matrix<double, 6, 6>(s.asDiagonal() * Li * s.asDiagonal()));
    EXPECT_EQ(mm.rank, t.rank);
    const Eigen::Matrix<double, 6, 6> back = s.asDiagonal() * mm.lambda * s.asDiagonal();
    EXPECT_LT((back - t.lambda).norm(), 1e-9 * t.lambda.norm());
  }
}

TEST(TaskInertia, SingularTensorIsTruncatedAndFlagged) {
  // The stretched iiwa (q = 0): joints 1, 3, 5 and 7 share an axis, the
  // flange cannot translate along it.
  const iiwa::Vector q = iiwa::Vector::Zero();
  const Jac J = iiwa::body_jacobian_iiwa_link_ee(q);
  const Eigen::Matrix<double, 6, 6> Li = J * iiwa_mass_matrix_inverse(q) * J.transpose();
  const TaskInertia<6> t = task_inertia<6>(Li);
  EXPECT_LT(t.rank, 6);
  EXPECT_TRUE(t.flags.has(Flag::kSingular));
  EXPECT_TRUE(t.lambda.allFinite());
  // A generalised inverse: Lambda Lambda^-1 Lambda = Lambda.
  EXPECT_LT((t.lambda * Li * t.lambda - t.lambda).norm(), 1e-9 * t.lambda.norm());
  Eigen::Matrix<double, 6, 6> bad = Li;
  bad(2, 4) = std::numeric_limits<double>::quiet_NaN();
  const TaskInertia<6> nan = task_inertia<6>(bad);
  EXPECT_TRUE(nan.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(nan.lambda, (Eigen::Matrix<double, 6, 6>::Zero()));
}

// task_inertia() inverts by Cholesky when 1 / trace(C^-1) proves that no
// eigenvalue of the Jacobi-scaled C is truncated, else by its
// eigen-decomposition: both give S C^+ S of the reference below, with the
// smallest eigenvalue swept across the tolerance (1e-9).
TEST(TaskInertia, CertifiedInverseAgreesWithTheEigenDecompositionAcrossTheTolerance) {
  std::srand(47u);  // Eigen's Random()
  int certified_region = 0, truncated = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Matrix3d Q = Eigen::HouseholderQR<Eigen::Matrix3d>(Eigen::Matrix3d::Random()).householderQ();
    const double smallest = std::pow(10.0, -11.0 + 8.0 * (trial % 40) / 39.0);  // 1e-11 to 1e-3
    const Eigen::Vector3d d(1.0, 0.3, smallest);
    // A block of three rows of one unit, in 1/kg for kg, g or t.
    const double unit = std::pow(1e3, trial % 3 - 1);
    const Eigen::Matrix3d Li = unit * (Q * d.asDiagonal() * Q.transpose());
    const TaskInertia<3> t = task_inertia<3>(Li);
    // The reference: Eigen's solver on C = S Li S, S = diag(Li)^-1/2.
    const Eigen::Vector3d s = Li.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::Matrix3d C = s.asDiagonal() * Li * s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(C);
    if (std::abs(eig.eigenvalues()[0] / kRankTolerance - 1.0) < 1e-3) continue;  // the threshold itself
    Eigen::Vector3d inverted = Eigen::Vector3d::Zero();
    int rank = 0;
    for (int k = 0; k < 3; ++k)
      if (eig.eigenvalues()[k] > kRankTolerance) {
        inverted[k] = 1.0 / eig.eigenvalues()[k];
        ++rank;
      }
    const Eigen::Matrix3d reference =
        s.asDiagonal() * eig.eigenvectors() * inverted.asDiagonal() * eig.eigenvectors().transpose() * s.asDiagonal();
    EXPECT_EQ(t.rank, rank) << "smallest eigenvalue of C " << eig.eigenvalues()[0];
    // Both are inverses of the kept part: forward errors of order its
    // condition number times eps.
    const double condition = eig.eigenvalues()[2] / eig.eigenvalues()[3 - rank];
    EXPECT_LT((t.lambda - reference).norm(), 64.0 * std::numeric_limits<double>::epsilon() * condition * reference.norm());
    certified_region += eig.eigenvalues()[0] > 3.0 * kRankTolerance;
    truncated += rank < 3;
  }
  EXPECT_GT(certified_region, 100);
  EXPECT_GT(truncated, 50);
}

// Configurations: random ones, and three singular ones (stretched; elbow
// straight with the wrist folded; shoulder and wrist aligned).
std::array<iiwa::Vector, 3> singular_configurations() {
  iiwa::Vector a = iiwa::Vector::Zero();
  iiwa::Vector b = iiwa::Vector::Zero();
  b << 0.3, 0.0, -0.4, 0.0, 0.5, 1.2, 0.1;
  iiwa::Vector c = iiwa::Vector::Zero();
  c << 0.0, 0.6, 0.0, -1.2, 0.0, 0.0, 0.7;
  return {a, b, c};
}

TEST(NullspaceProjection, DynamicallyConsistentProjectorAgainstEquations) {
  Random rnd(32u);
  double worst_direct = 0.0, worst_idem = 0.0, worst_accel = 0.0;
  auto check = [&](const iiwa::Vector& q, TaskRows rows, bool compare) {
    const iiwa::Matrix M_inv = iiwa_mass_matrix_inverse(q);
    const Jac J = task_rows<iiwa::kDof>(iiwa::body_jacobian_iiwa_link_ee(q), rows);
    const NullspaceProjector<iiwa::kDof> P = nullspace_projector<iiwa::kDof>(iiwa::body_jacobian_iiwa_link_ee(q), M_inv, rows);
    const double n = P.N_tau.norm();
    worst_idem = std::max(worst_idem, (P.N_tau * P.N_tau - P.N_tau).norm() / n);
    // No torque the projector passes accelerates the task: J M^-1 N = 0.
    worst_accel = std::max(worst_accel, (J * M_inv * P.N_tau).norm() / ((J * M_inv).norm() * n));
    if (compare) {
      const Eigen::MatrixXd Jr = rows == TaskRows::kTranslation ? Eigen::MatrixXd(J.topRows<3>()) : Eigen::MatrixXd(J);
      const Eigen::MatrixXd direct = textbook_projector(Jr, M_inv);
      worst_direct = std::max(worst_direct, (P.N_tau - direct).norm() / direct.norm());
    }
  };
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    check(q, TaskRows::kTranslation, true);
    check(q, TaskRows::kBoth, true);
  }
  for (const iiwa::Vector& q : singular_configurations()) {
    check(q, TaskRows::kTranslation, false);
    check(q, TaskRows::kBoth, false);
  }
  // Random configurations keep the task inertia's condition number below
  // ~1e6 in these trials; the textbook inverse then agrees to ~1e-10.
  EXPECT_LT(worst_direct, 1e-8);
  // Idempotence and J M^-1 N = 0 hold to rounding, also at singularities
  // (the truncated inverse is a generalised inverse). The kept eigenvalues of
  // the scaled tensor are >= kRankTolerance = 1e-9, so rounding is bounded by
  // ~eps / 1e-9 ~ 2e-7 relative, and J M^-1 N leaks at most ~1e-9 along the
  // truncated directions; 1e-6 is that bound (measured: ~2e-11 and ~1e-13).
  EXPECT_LT(worst_idem, 1e-6);
  EXPECT_LT(worst_accel, 1e-6);
  record("worst_relative_projector_error", worst_direct);
  record("worst_idempotence_error", worst_idem);
  record("worst_task_acceleration_leak", worst_accel);
}

TEST(NullspaceProjection, KinematicProjectorIsSymmetricAndPassesNoTaskRowTorque) {
  Random rnd(33u);
  for (int trial = 0; trial < 100; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const Jac J = iiwa::body_jacobian_iiwa_link_ee(q);
    const NullspaceProjector<iiwa::kDof> P = nullspace_projector<iiwa::kDof>(J, iiwa::Matrix::Identity());
    EXPECT_LT((P.N_tau - P.N_tau.transpose()).norm(), 1e-9);
    EXPECT_LT((P.N_tau * P.N_tau - P.N_tau).norm(), 1e-9);
    // J N = 0: no component along J's rows (the Moore-Penrose projector).
    EXPECT_LT((J * P.N_tau).norm(), 1e-9 * J.norm());
    // Against I - J^+ J with Eigen's complete orthogonal decomposition.
    const Eigen::MatrixXd pinv = cod_pseudo_inverse(J);
    const Eigen::MatrixXd direct = Eigen::MatrixXd::Identity(7, 7) - pinv * Eigen::MatrixXd(J);
    EXPECT_LT((P.N_tau - direct).norm(), 1e-8);
  }
}

// Eq. (3.42) for three tasks (flange translation, elbow translation, flange
// rotation) against the nested formula written out, and the soft priority:
// tau^1 alone decides task 1's acceleration; task 3's torque does reach
// task 2 through N^1 N^2.
TEST(NullspaceProjection, SuccessiveCompositionAndSoftPriority) {
  Random rnd(34u);
  int reaches_task2 = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const iiwa::Matrix M_inv = iiwa_mass_matrix_inverse(q);
    const Jac J_ee = iiwa::body_jacobian_iiwa_link_ee(q);
    const std::array<Jac, 3> J = {task_rows<7>(J_ee, TaskRows::kTranslation),
                                  task_rows<7>(iiwa_body_jacobian(q, 4), TaskRows::kTranslation),
                                  task_rows<7>(J_ee, TaskRows::kRotation)};
    std::array<NullspaceProjector<7>, 3> P;
    std::array<iiwa::Vector, 3> tau;
    for (std::size_t i = 0; i < 3; ++i) {
      P[i] = nullspace_projector<7>(J[i], M_inv, i == 2 ? TaskRows::kRotation : TaskRows::kTranslation);
      tau[i] = task_torque<7>(J[i], rnd.matrix<6, 1>(100.0));
    }
    const iiwa::Vector got = successive_projection<7, 3>(tau, P);
    const iiwa::Vector direct = tau[0] + P[0].N_tau * (tau[1] + P[1].N_tau * tau[2]);
    EXPECT_LT((got - direct).norm(), 1e-12 * direct.norm());
    // Task 1 sees only tau^1.
    const Eigen::Matrix<double, 6, 1> a1 = J[0] * M_inv * (got - tau[0]);
    EXPECT_LT(a1.norm(), 1e-9 * (J[0] * M_inv).norm() * got.norm());
    // Task 2 is reached by N^1 N^2 tau^3 in general (not an augmented
    // projector).
    const Eigen::Matrix<double, 6, 1> a2 = J[1] * M_inv * P[0].N_tau * P[1].N_tau * tau[2];
    if (a2.norm() > 1e-6 * (J[1] * M_inv).norm() * tau[2].norm()) {
      ++reaches_task2;
    }
  }
  EXPECT_GT(reaches_task2, 50);
}

// The decoupled torque J^T Lambda F against J^T (J M^-1 J^T)^-1 F.
TEST(NullspaceProjection, DecoupledTaskTorque) {
  Random rnd(35u);
  for (int trial = 0; trial < 100; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const iiwa::Matrix M_inv = iiwa_mass_matrix_inverse(q);
    const Jac J = iiwa::body_jacobian_iiwa_link_ee(q);
    const NullspaceProjector<7> P = nullspace_projector<7>(J, M_inv);
    if (P.rank < 6) {
      continue;
    }
    const Eigen::Matrix<double, 6, 1> F = rnd.matrix<6, 1>(10.0);
    const Eigen::VectorXd direct =
        Eigen::MatrixXd(J).transpose() * (lu_inverse(J * M_inv * J.transpose()) * F);
    EXPECT_LT((decoupled_task_torque<7>(J, P, F) - direct).norm(), 1e-8 * direct.norm());
  }
}

TEST(NullspaceProjection, NonFiniteInputPassesEverything) {
  Jac J = Jac::Zero();
  J(0, 0) = std::numeric_limits<double>::infinity();
  const NullspaceProjector<7> P = nullspace_projector<7>(J, iiwa::Matrix::Identity());
  EXPECT_TRUE(P.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(P.N_tau, iiwa::Matrix::Identity());
}

}  // namespace
}  // namespace bondc::control::test
