// Constrained task masses and inertias with their stiffness scaling (eqs.
// 3.21-3.33) against eqs. (3.21)-(3.25) and (3.28)-(3.32) written out with a
// dynamic-size eigen-decomposition, on random blocks and on experiment 1's
// hierarchy on the iiwa.

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/consistent_task_hierarchy.h"
#include "bondc/control/constrained_task_inertia.h"
#include "bondc/control/constrained_task_mass.h"
#include "measured.h"
#include "random_inputs.h"
#include "textbook.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;

constexpr double kIiwaMass = 26.334;  // m^rob, appendix F

// Eqs. (3.21)-(3.25) as printed: m_j = 1/(u^T L u), gamma = 1 or a m / m_j,
// K' = sum u (gamma u^T K u) u^T. `eccentricity` > 0 switches to eqs.
// (3.28)-(3.32) with mu = b I_min / I_r.
Eigen::MatrixXd direct_scaled(const Eigen::Matrix3d& L, const Eigen::Matrix3d& K, double a_m, double eccentricity,
                              Eigen::VectorXd& factors) {
  const SymmetricEigen eig = symmetric_eigen(L);
  Eigen::VectorXd values(3);
  for (int j = 0; j < 3; ++j) {
    const Eigen::VectorXd u = eig.vectors.col(j);
    values[j] = 1.0 / u.dot(Eigen::MatrixXd(L) * u);  // eqs. (3.21), (3.28)
  }
  const double I_min = values.minCoeff();
  Eigen::MatrixXd Kp = Eigen::MatrixXd::Zero(3, 3);
  factors.resize(3);
  for (int j = 0; j < 3; ++j) {
    const Eigen::VectorXd u = eig.vectors.col(j);
    double f = 1.0;
    if (eccentricity > 0.0) {
      if (values[j] / I_min > eccentricity) {
        f = eccentricity * I_min / values[j];  // eq. (3.31)
      }
    } else if (values[j] > a_m) {
      f = a_m / values[j];  // eq. (3.24)
    }
    factors[j] = f;
    const double k = u.dot(Eigen::MatrixXd(K) * u);  // eqs. (3.23), (3.30)
    Kp += u * (f * k) * u.transpose();               // eqs. (3.25), (3.32)
  }
  return Kp;
}

// For K = k I (every experiment of the dissertation) the kernel is eq. (3.25)
// exactly; the factors are the printed ones, in [0, 1].
TEST(ConstrainedTaskMass, IsotropicStiffnessMatchesEquations321To325) {
  Random rnd(51u);
  double worst = 0.0;
  int conflicts = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    // Task masses from 0.5 to 50 kg against a m_rob = 7.9 kg.
    const Eigen::Matrix3d L = rnd.spd<3>(0.02, 2.0);
    const Eigen::Matrix3d K = rnd.uniform(100.0, 2000.0) * Eigen::Matrix3d::Identity();
    Eigen::VectorXd f;
    const Eigen::MatrixXd direct = direct_scaled(L, K, kDefaultMassRatio * kIiwaMass, 0.0, f);
    const PrincipalStiffnessScaling s = constrained_task_mass(L, L, K, kIiwaMass);
    worst = std::max(worst, (s.K_scaled - direct).norm() / K.norm());
    for (int j = 0; j < 3; ++j) {
      EXPECT_GE(s.factors[j], 0.0);
      EXPECT_LE(s.factors[j], 1.0);
      EXPECT_NEAR(s.values[j], 1.0 / s.mobilities[j], 1e-12 * s.values[j]);
    }
    // The same multiset of factors (eigenvector order may differ).
    Eigen::Vector3d a = s.factors, b = f;
    std::sort(a.data(), a.data() + 3);
    std::sort(b.data(), b.data() + 3);
    EXPECT_LT((a - b).norm(), 1e-12);
    if (s.flags.has(Flag::kConflict)) {
      ++conflicts;
    }
  }
  // Two symmetric eigen-decompositions of well-separated 3x3 matrices.
  EXPECT_LT(worst, 1e-12);
  EXPECT_GT(conflicts, 100);
  record("worst_relative_ctm_error", worst);
}

// For any K (not aligned): directions without conflict are untouched, i.e.
// K' = K on the span of the directions with gamma = 1, and K' = K exactly
// when no direction is in conflict; u^T K' u = gamma u^T K u along each.
TEST(ConstrainedTaskMass, ConsistentDirectionsUntouched) {
  Random rnd(52u);
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Matrix3d L = rnd.spd<3>(0.02, 2.0);
    const Eigen::Matrix3d K = rnd.spd<3>(50.0, 3000.0);
    const PrincipalStiffnessScaling s = constrained_task_mass(L, L, K, kIiwaMass);
    Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d u = s.directions.col(j);
      EXPECT_NEAR(u.dot(s.K_scaled * u), s.factors[j] * u.dot(K * u), 1e-11 * K.norm());
      if (s.factors[j] == 1.0) {
        P += u * u.transpose();
      }
    }
    EXPECT_LT((P * s.K_scaled * P - P * K * P).norm(), 1e-11 * K.norm());
    // Symmetric positive semi-definite.
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(s.K_scaled).eigenvalues()[0], -1e-11 * K.norm());
    // No conflict at a huge mass ratio: K' = K.
    const PrincipalStiffnessScaling none = constrained_task_mass(L, L, K, kIiwaMass, 1e6);
    EXPECT_TRUE(none.flags.none());
    EXPECT_LT((none.K_scaled - K).norm(), 1e-12 * K.norm());
  }
}

TEST(ConstrainedTaskMass, UnboundedDirectionLosesItsStiffness) {
  // No consistent motion along z (mobility zero up to projection noise).
  const Eigen::Matrix3d L = Eigen::Vector3d(0.5, 0.4, 1e-17).asDiagonal();
  const Eigen::Matrix3d reference = Eigen::Vector3d(0.6, 0.5, 0.3).asDiagonal();
  const Eigen::Matrix3d K = 500.0 * Eigen::Matrix3d::Identity();
  const PrincipalStiffnessScaling s = constrained_task_mass(L, reference, K, kIiwaMass);
  EXPECT_TRUE(s.flags.has(Flag::kUnbounded));
  EXPECT_TRUE(s.unbounded[2]);
  EXPECT_EQ(s.factors[2], 0.0);
  EXPECT_EQ(s.values[2], std::numeric_limits<double>::infinity());
  EXPECT_NEAR(s.K_scaled(2, 2), 0.0, 1e-12);
  EXPECT_NEAR(s.K_scaled(0, 0), 500.0, 1e-9);
  Eigen::Matrix3d bad = L;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const PrincipalStiffnessScaling nan = constrained_task_mass(bad, reference, K, kIiwaMass);
  EXPECT_TRUE(nan.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(nan.K_scaled, Eigen::Matrix3d::Zero());
}

TEST(ConstrainedTaskInertia, MatchesEquations328To332) {
  Random rnd(53u);
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    // Inertias from 0.05 to 500 kg m^2; eccentricities 2 to 1400.
    const Eigen::Matrix3d L = rnd.spd<3>(2e-3, 20.0);
    const Eigen::Matrix3d K = rnd.uniform(10.0, 200.0) * Eigen::Matrix3d::Identity();
    const double b = trial % 2 == 0 ? 2.0 + rnd.uniform(0.0, 20.0) : kDefaultEccentricity;
    Eigen::VectorXd f;
    const Eigen::MatrixXd direct = direct_scaled(L, K, 0.0, b, f);
    const PrincipalStiffnessScaling s = constrained_task_inertia(L, L, K, b);
    worst = std::max(worst, (s.K_scaled - direct).norm() / K.norm());
    // The minor axis (largest mobility, first) is never scaled.
    EXPECT_EQ(s.factors[0], 1.0);
    for (int r = 0; r < 3; ++r) {
      EXPECT_GE(s.factors[r], 0.0);
      EXPECT_LE(s.factors[r], 1.0);
    }
  }
  EXPECT_LT(worst, 1e-12);
  record("worst_relative_cti_error", worst);
}

TEST(ConstrainedTaskInertia, FullyConflictingTaskLosesAllStiffness) {
  const Eigen::Matrix3d L = Eigen::Matrix3d::Identity() * 1e-18;
  const Eigen::Matrix3d reference = Eigen::Matrix3d::Identity() * 2.0;
  const PrincipalStiffnessScaling s = constrained_task_inertia(L, reference, 60.0 * Eigen::Matrix3d::Identity());
  EXPECT_TRUE(s.flags.has(Flag::kUnbounded));
  EXPECT_EQ(s.factors, Eigen::Vector3d::Zero());
  EXPECT_LT(s.K_scaled.norm(), 1e-12);
}

// Experiment 1 (sec. 3.5.1) at its initial configuration (table F.1) and at
// random ones: main task the flange translation, subordinate the elbow
// translation. The CTM of the elbow (kg) are finite and positive where the
// block is regular, and the scaled stiffness follows eq. (3.25).
TEST(ConstrainedTaskMass, ExperimentOneOnTheIiwa) {
  Random rnd(54u);
  iiwa::Vector q0;
  q0 << -15.80, 30.00, 24.23, -90.49, 6.48, -60.00, 36.48;
  q0 *= M_PI / 180.0;
  double worst = 0.0;
  for (int trial = 0; trial < 101; ++trial) {
    const iiwa::Vector q = trial == 0 ? q0 : rnd.iiwa_configuration();
    ConsistentTaskHierarchy<7> h(iiwa_mass_matrix_inverse(q));
    (void)h.add(iiwa::body_jacobian_iiwa_link_ee(q), TaskRows::kTranslation);
    const ConsistentTask<7> t2 = h.add(iiwa_body_jacobian(q, 4), TaskRows::kTranslation);
    const Eigen::Matrix3d L = t2.lambda_c_inv.topLeftCorner<3, 3>();
    const Eigen::Matrix3d K = 500.0 * Eigen::Matrix3d::Identity();
    const PrincipalStiffnessScaling s =
        constrained_task_mass(L, t2.lambda_inv.topLeftCorner<3, 3>(), K, kIiwaMass);
    if (trial == 0) {
      record("experiment1_ctm_kg_0", s.values[0]);
      record("experiment1_ctm_kg_1", s.values[1]);
      record("experiment1_ctm_kg_2", s.values[2]);
    }
    if (!s.flags.has(Flag::kUnbounded)) {
      Eigen::VectorXd f;
      const Eigen::MatrixXd direct = direct_scaled(L, K, kDefaultMassRatio * kIiwaMass, 0.0, f);
      worst = std::max(worst, (s.K_scaled - direct).norm() / K.norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace bondc::control::test
