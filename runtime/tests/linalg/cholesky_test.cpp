// bondc/linalg/cholesky.h against Eigen's LLT on random symmetric positive
// definite matrices of condition 1 to 1e8 (the iiwa's M(q) has about 1e3),
// and its defined output for matrices that are not positive definite.

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "bondc/linalg/cholesky.h"

namespace bondc::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Q diag(d) Q^T with Q random orthogonal and d log-uniform in [1, kappa],
// times 10^U(-3, 3).
template <int N>
Eigen::Matrix<double, N, N> random_spd(std::mt19937_64& rng, double kappa) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::Matrix<double, N, N> G;
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) G(i, j) = normal(rng);
  const Eigen::Matrix<double, N, N> Q = Eigen::HouseholderQR<Eigen::Matrix<double, N, N>>(G).householderQ();
  Eigen::Matrix<double, N, 1> d;
  for (int i = 0; i < N; ++i) d[i] = std::pow(kappa, uniform(rng));
  d[0] = 1.0;
  d[N - 1] = kappa;
  const double scale = std::pow(10.0, 6.0 * uniform(rng) - 3.0);
  return scale * Q * d.asDiagonal() * Q.transpose();
}

template <int N>
void check_against_eigen(int draws) {
  std::mt19937_64 rng(20261225u + N);
  double worst = 0.0, worst_residual = 0.0;
  for (const double kappa : {1.0, 1e2, 1e4, 1e6, 1e8}) {
    for (int k = 0; k < draws; ++k) {
      const Eigen::Matrix<double, N, N> A = random_spd<N>(rng, kappa);
      const Eigen::Matrix<double, N, N> X = linalg::spd_inverse<N>(A);
      const Eigen::Matrix<double, N, N> reference =
          Eigen::LLT<Eigen::Matrix<double, N, N>>(A).solve(Eigen::Matrix<double, N, N>::Identity());
      ASSERT_TRUE(X.allFinite());
      EXPECT_EQ(X, X.transpose());
      // Both are backward stable: each within about N kappa eps of A^-1.
      const double error = (X - reference).norm() / reference.norm() / (N * kappa * kEps);
      const double residual =
          (A * X - Eigen::Matrix<double, N, N>::Identity()).norm() / (N * kappa * kEps);
      worst = std::max(worst, error);
      worst_residual = std::max(worst_residual, residual);
    }
  }
  EXPECT_LT(worst, 4.0) << "relative difference from Eigen, in units of N kappa eps";
  EXPECT_LT(worst_residual, 4.0) << "||A X - I||_F in units of N kappa eps";
}

TEST(Cholesky, InverseAgreesWithEigensLltAcrossConditionNumbers) {
  check_against_eigen<3>(2000);
  check_against_eigen<6>(2000);
  check_against_eigen<7>(2000);
}

TEST(Cholesky, FactorReproducesTheMatrix) {
  std::mt19937_64 rng(7u);
  for (int k = 0; k < 1000; ++k) {
    const Eigen::Matrix<double, 7, 7> A = random_spd<7>(rng, 1e4);
    Eigen::Matrix<double, 7, 7> L;
    ASSERT_TRUE(linalg::cholesky<7>(A, L));
    EXPECT_TRUE(L.isLowerTriangular(0.0));
    EXPECT_TRUE((L.diagonal().array() > 0.0).all());
    EXPECT_LT((L * L.transpose() - A).norm(), 16.0 * kEps * A.norm());
    const Eigen::Matrix<double, 7, 7> X = linalg::lower_triangular_inverse<7>(L);
    EXPECT_TRUE(X.isLowerTriangular(0.0));
    EXPECT_LT((L * X - Eigen::Matrix<double, 7, 7>::Identity()).norm(), 1e4 * 16.0 * kEps);
  }
}

TEST(Cholesky, NotPositiveDefiniteGivesNaN) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Matrix3d indefinite = Eigen::Vector3d(1.0, -1.0, 2.0).asDiagonal();
  Eigen::Matrix3d singular = Eigen::Vector3d(1.0, 0.0, 2.0).asDiagonal();
  Eigen::Matrix3d with_nan = Eigen::Matrix3d::Identity();
  with_nan(2, 1) = nan;
  Eigen::Matrix3d with_inf = Eigen::Matrix3d::Identity();
  with_inf(1, 1) = inf;
  for (const Eigen::Matrix3d& A : {indefinite, singular, with_nan, with_inf, Eigen::Matrix3d(Eigen::Matrix3d::Zero())}) {
    Eigen::Matrix3d L;
    EXPECT_FALSE(linalg::cholesky<3>(A, L)) << A;
    EXPECT_TRUE(linalg::spd_inverse<3>(A).array().isNaN().all()) << A;
  }
}

// 1 / trace(A^-1) lies in [lambda_min / N, lambda_min]; the inverse it hands
// back is spd_inverse()'s; 0 for a matrix that is not positive definite.
TEST(Cholesky, SmallestEigenvalueBoundBracketsTheSmallestEigenvalue) {
  std::mt19937_64 rng(13u);
  for (const double kappa : {1.0, 1e3, 1e8}) {
    for (int k = 0; k < 500; ++k) {
      const Eigen::Matrix<double, 7, 7> A = random_spd<7>(rng, kappa);
      const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 7, 7>>(A).eigenvalues()[0];
      Eigen::Matrix<double, 7, 7> inverse;
      const double bound = linalg::smallest_eigenvalue_bound<7>(A, &inverse);
      EXPECT_LE(bound, lambda_min * (1.0 + 64.0 * 7.0 * kappa * kEps));
      EXPECT_GE(bound, lambda_min / 7.0 * (1.0 - 64.0 * 7.0 * kappa * kEps));
      EXPECT_EQ(inverse, linalg::spd_inverse<7>(A));
    }
  }
  Eigen::Matrix3d singular = Eigen::Vector3d(1.0, 0.0, 2.0).asDiagonal();
  EXPECT_EQ(linalg::smallest_eigenvalue_bound<3>(singular), 0.0);
  Eigen::Matrix3d with_nan = Eigen::Matrix3d::Identity();
  with_nan(1, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(linalg::smallest_eigenvalue_bound<3>(with_nan), 0.0);
}

TEST(Cholesky, ReadsOnlyTheLowerTriangle) {
  std::mt19937_64 rng(11u);
  const Eigen::Matrix<double, 7, 7> A = random_spd<7>(rng, 1e3);
  Eigen::Matrix<double, 7, 7> garbage_above = A;
  garbage_above.triangularView<Eigen::StrictlyUpper>().setConstant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(linalg::spd_inverse<7>(garbage_above), linalg::spd_inverse<7>(A));
}

}  // namespace
}  // namespace bondc::test
