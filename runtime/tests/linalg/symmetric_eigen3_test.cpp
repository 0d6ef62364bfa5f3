// symmetric_eigen3() against Eigen's iterative SelfAdjointEigenSolver over
// 10^6 random and near-degenerate symmetric matrices, with the bounds its
// header documents: orthogonality 16 eps, residual 64 eps ||A||, eigenvalues
// 80 eps ||A||, invariant subspaces 80 eps ||A|| / gap. The reference is not
// exact either; its own error is bounded a posteriori by its residual and
// orthogonality (the same first-order argument), and the comparisons allow
// the sum of the two.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <gtest/gtest.h>

#include "bondc/linalg/symmetric_eigen3.h"

namespace bondc::test {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// The header's bounds, in units of eps (times ||A||_F where it says so).
constexpr double kOrthogonality = 16.0;
constexpr double kResidual = 64.0;
constexpr double kEigenvalue = 80.0;

// The kinds of spectra the test draws, each rotated by a random orthogonal
// matrix and scaled by 10^U(-6, 6).
enum class Spectrum { kRandom, kRepeatedPair, kTriple, kSplitTriple, kSplitPair, kRankOne, kRankTwo, kCount };

struct Draw {
  std::mt19937_64 rng{20261215u};
  std::normal_distribution<double> normal{0.0, 1.0};
  std::uniform_real_distribution<double> uniform{0.0, 1.0};

  Eigen::Matrix3d rotation() {
    Eigen::Matrix3d X;
    for (int i = 0; i < 9; ++i) X.data()[i] = normal(rng);
    return Eigen::HouseholderQR<Eigen::Matrix3d>(X).householderQ();
  }
  Eigen::Matrix3d matrix(Spectrum kind) {
    const double scale = std::pow(10.0, -6.0 + 12.0 * uniform(rng));
    if (kind == Spectrum::kRandom) {
      Eigen::Matrix3d X;
      for (int i = 0; i < 9; ++i) X.data()[i] = normal(rng);
      return scale * (X + X.transpose());
    }
    const double a = normal(rng), b = normal(rng);
    const double split = 1e-8;
    Eigen::Vector3d d;
    switch (kind) {
      case Spectrum::kRepeatedPair: d << a, a, b; break;
      case Spectrum::kTriple: d << a, a, a; break;
      case Spectrum::kSplitTriple: d << a, a * (1.0 + split * normal(rng)), a * (1.0 + split * normal(rng)); break;
      case Spectrum::kSplitPair: d << a, a * (1.0 + split * normal(rng)), b; break;
      case Spectrum::kRankOne: d << 0.0, 0.0, a; break;
      default: d << 0.0, a, b; break;  // kRankTwo
    }
    const Eigen::Matrix3d Q = rotation();
    const Eigen::Matrix3d A = scale * Q * d.asDiagonal() * Q.transpose();
    return 0.5 * (A + A.transpose());
  }
};

double orthogonality(const Eigen::Matrix3d& V) { return (V.transpose() * V - Eigen::Matrix3d::Identity()).norm(); }
double residual(const Eigen::Matrix3d& A, const Eigen::Vector3d& values, const Eigen::Matrix3d& V) {
  return (A * V - V * values.asDiagonal()).norm();
}

// The worst of each measure over the draws, in units of eps (and ||A||).
struct Worst {
  double orthogonality = 0.0, residual = 0.0, eigenvalue = 0.0, subspace = 0.0, reference_residual = 0.0;
  int subspaces_checked = 0;
};

void check(const Eigen::Matrix3d& A, Worst& worst) {
  const double norm = A.norm();
  const linalg::SymmetricEigen3 e = linalg::symmetric_eigen3(A);
  ASSERT_TRUE(e.finite);
  const double orth = orthogonality(e.vectors) / kEps;
  const double res = residual(A, e.values, e.vectors) / (kEps * norm);
  ASSERT_LE(orth, kOrthogonality) << A;
  ASSERT_LE(res, kResidual) << A;
  worst.orthogonality = std::max(worst.orthogonality, orth);
  worst.residual = std::max(worst.residual, res);

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ref(A);
  const Eigen::Vector3d& lr = ref.eigenvalues();
  const Eigen::Matrix3d& Vr = ref.eigenvectors();
  const double ref_res = residual(A, lr, Vr);
  worst.reference_residual = std::max(worst.reference_residual, ref_res / (kEps * norm));
  // Error bounds on both results (absolute): the sum bounds their distance.
  const double ref_bound = ref_res + orthogonality(Vr) * norm;
  const double total = kEigenvalue * kEps * norm + ref_bound;
  for (int i = 0; i < 3; ++i) {
    const double err = std::fabs(e.values[i] - lr[i]);
    ASSERT_LE(err, total) << "eigenvalue " << i << " of\n" << A;
    worst.eigenvalue = std::max(worst.eigenvalue, err / (kEps * norm));
  }
  // The invariant subspaces split at each gap between sorted eigenvalues:
  // the first k eigenvectors against the reference's other 3 - k
  // (Davis-Kahan sin(Theta) with both residuals; only where the gap is well
  // above the errors, else the bound says nothing).
  for (int k = 1; k < 3; ++k) {
    const double gap = lr[k] - lr[k - 1];
    if (!(gap > 4.0 * total)) continue;
    const double sin_theta = (Vr.rightCols(3 - k).transpose() * e.vectors.leftCols(k)).norm();
    ASSERT_LE(sin_theta, total / (gap - 2.0 * total)) << "split " << k << " of\n" << A;
    worst.subspace = std::max(worst.subspace, sin_theta * gap / (kEps * norm));
    ++worst.subspaces_checked;
  }
}

TEST(SymmetricEigen3, AgreesWithTheIterativeSolverOnAMillionMatrices) {
  Draw draw;
  constexpr int kCount = 1000000;
  constexpr int kKinds = static_cast<int>(Spectrum::kCount);
  Worst worst[kKinds];
  for (int i = 0; i < kCount; ++i) {
    const int kind = i % kKinds;
    check(draw.matrix(static_cast<Spectrum>(kind)), worst[kind]);
    if (HasFatalFailure()) return;
  }
  const char* names[kKinds] = {"random", "repeated pair", "triple", "1e-8 split triple", "1e-8 split pair",
                               "rank one", "rank two"};
  for (int k = 0; k < kKinds; ++k) {
    std::printf("%-18s orthogonality %5.2f eps, residual %5.2f eps|A| (reference %5.2f), eigenvalues %5.2f eps|A|, "
                "subspaces %5.2f eps|A|/gap (%d checked)\n",
                names[k], worst[k].orthogonality, worst[k].residual, worst[k].reference_residual,
                worst[k].eigenvalue, worst[k].subspace, worst[k].subspaces_checked);
  }
}

// Exact cases: diagonal, scalar, zero, and extreme scales.
TEST(SymmetricEigen3, ExactAndExtremeInputs) {
  Worst worst;
  const Eigen::Matrix3d diagonal = Eigen::Vector3d(3.0, -1.0, 2.0).asDiagonal();
  const linalg::SymmetricEigen3 d = linalg::symmetric_eigen3(diagonal);
  EXPECT_TRUE(d.finite);
  EXPECT_NEAR(d.values[0], -1.0, 4.0 * kEps);
  EXPECT_NEAR(d.values[1], 2.0, 4.0 * kEps);
  EXPECT_NEAR(d.values[2], 3.0, 4.0 * kEps);
  check(diagonal, worst);

  const linalg::SymmetricEigen3 s = linalg::symmetric_eigen3(2.5 * Eigen::Matrix3d::Identity());
  EXPECT_EQ(s.values, Eigen::Vector3d::Constant(2.5));
  EXPECT_EQ(s.vectors, Eigen::Matrix3d::Identity());

  const linalg::SymmetricEigen3 z = linalg::symmetric_eigen3(Eigen::Matrix3d::Zero());
  EXPECT_TRUE(z.finite);
  EXPECT_EQ(z.values, Eigen::Vector3d::Zero());

  Draw draw;
  for (const double scale : {1e-300, 1e-160, 1e160, 1e300}) {
    for (int k = 0; k < 100; ++k) {
      const Eigen::Matrix3d A = draw.matrix(static_cast<Spectrum>(k % static_cast<int>(Spectrum::kCount)));
      const linalg::SymmetricEigen3 e = linalg::symmetric_eigen3(scale * A);
      ASSERT_TRUE(e.finite);
      ASSERT_TRUE(e.values.allFinite()) << scale;
      const double norm = scale * A.norm();
      EXPECT_LE(orthogonality(e.vectors), kOrthogonality * kEps) << scale;
      // The residual in units of the scale, so that 1e300^2 does not overflow.
      EXPECT_LE(residual(A, e.values / scale, e.vectors), kResidual * kEps * norm / scale) << scale;
    }
  }
  // Only the lower triangle is read, as by Eigen's solver.
  Eigen::Matrix3d lower = draw.matrix(Spectrum::kRandom);
  const linalg::SymmetricEigen3 full = linalg::symmetric_eigen3(lower);
  lower.triangularView<Eigen::StrictlyUpper>().setConstant(std::numeric_limits<double>::quiet_NaN());
  const linalg::SymmetricEigen3 half = linalg::symmetric_eigen3(lower);
  EXPECT_EQ(full.values, half.values);
  EXPECT_EQ(full.vectors, half.vectors);
}

// A NaN or an infinity in the lower triangle: flagged, NaN eigenvalues,
// identity eigenvectors.
TEST(SymmetricEigen3, NonFiniteInputIsFlagged) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j <= i; ++j) {
        Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
        A(i, j) = bad;
        const linalg::SymmetricEigen3 e = linalg::symmetric_eigen3(A);
        EXPECT_FALSE(e.finite);
        EXPECT_TRUE(e.values.array().isNaN().all());
        EXPECT_EQ(e.vectors, Eigen::Matrix3d::Identity());
      }
    }
  }
}

}  // namespace
}  // namespace bondc::test
