#pragma once
/// @file
/// Cholesky factorisation and inverse of small symmetric positive definite
/// matrices of a fixed size N, as plain loops.
///
/// Eigen's LLT factors a fixed-size matrix with dynamic-size blocks and
/// solves LLT::solve(I) through its general triangular-matrix solver and
/// GEMM kernel, which for N = 7 cost more than the arithmetic (about 5 % of
/// a three-task controller's step() in perf). These loops do the same
/// N^3/3 + N^3/3 multiply-adds with no branch on the data but the pivot test,
/// no allocation and no exception (the real-time rules of docs/design.md).
///
/// Accuracy is that of any Cholesky-based inverse (Higham, Accuracy and
/// Stability of Numerical Algorithms, ch. 10 and 14): a relative error of
/// about N kappa(A) eps, which the test checks against Eigen's LLT on random
/// matrices of condition up to 1e8 (runtime_linalg_test).

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace bondc::linalg {

/// The lower triangular L with positive diagonal and A = L L^T, from A's
/// lower triangle (the upper one is not read). Returns false, with L
/// unspecified, when a pivot is not positive and finite: A is not positive
/// definite to working precision, or holds a NaN or an infinity.
template <int N>
[[nodiscard]] bool cholesky(const Eigen::Matrix<double, N, N>& A, Eigen::Matrix<double, N, N>& L) noexcept {
  L.setZero();
  for (int j = 0; j < N; ++j) {
    double pivot = A(j, j);
    for (int k = 0; k < j; ++k) {
      pivot -= L(j, k) * L(j, k);
    }
    // Also false for a NaN pivot, which fails every comparison.
    if (!(pivot > 0.0) || !(pivot < std::numeric_limits<double>::infinity())) {
      return false;
    }
    const double d = std::sqrt(pivot);
    L(j, j) = d;
    const double inv_d = 1.0 / d;
    for (int i = j + 1; i < N; ++i) {
      double s = A(i, j);
      for (int k = 0; k < j; ++k) {
        s -= L(i, k) * L(j, k);
      }
      L(i, j) = s * inv_d;
    }
  }
  return true;
}

/// L^-1 of a lower triangular L with non-zero diagonal (lower triangular too),
/// by forward substitution column by column: N^3/6 multiply-adds.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> lower_triangular_inverse(const Eigen::Matrix<double, N, N>& L) noexcept {
  Eigen::Matrix<double, N, N> X = Eigen::Matrix<double, N, N>::Zero();
  for (int j = 0; j < N; ++j) {
    X(j, j) = 1.0 / L(j, j);
    for (int i = j + 1; i < N; ++i) {
      double s = 0.0;
      for (int k = j; k < i; ++k) {
        s += L(i, k) * X(k, j);
      }
      X(i, j) = -s / L(i, i);
    }
  }
  return X;
}

namespace detail {

/// X^T X for a lower triangular X, exactly symmetric.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> lower_gram(const Eigen::Matrix<double, N, N>& X) noexcept {
  Eigen::Matrix<double, N, N> out;
  for (int j = 0; j < N; ++j) {
    for (int i = j; i < N; ++i) {
      double s = 0.0;  // (X^T X)(i, j) = sum over k >= i of X(k, i) X(k, j)
      for (int k = i; k < N; ++k) {
        s += X(k, i) * X(k, j);
      }
      out(i, j) = s;
      out(j, i) = s;
    }
  }
  return out;
}

}  // namespace detail

/// A^-1 = L^-T L^-1 of a symmetric positive definite A (its lower triangle is
/// read), exactly symmetric. Every entry is NaN when A is not positive
/// definite to working precision (cholesky() fails), so that a caller's
/// allFinite() check sees it.
template <int N>
[[nodiscard]] Eigen::Matrix<double, N, N> spd_inverse(const Eigen::Matrix<double, N, N>& A) noexcept {
  Eigen::Matrix<double, N, N> L;
  if (!cholesky<N>(A, L)) {
    return Eigen::Matrix<double, N, N>::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  return detail::lower_gram<N>(lower_triangular_inverse<N>(L));
}

/// 1 / trace(A^-1) of a symmetric positive definite A (its lower triangle is
/// read), a lower bound on its smallest eigenvalue (and at least 1/N of it):
/// the certificate that lets a caller skip an eigen-decomposition when no
/// eigenvalue can be below its threshold. trace(A^-1) = ||L^-1||_F^2 for
/// A = L L^T. 0 when A is not positive definite to working precision.
/// `inverse`, when given and the result is positive, receives A^-1
/// (spd_inverse(), from the same factor).
template <int N>
[[nodiscard]] double smallest_eigenvalue_bound(const Eigen::Matrix<double, N, N>& A,
                                               Eigen::Matrix<double, N, N>* inverse = nullptr) noexcept {
  Eigen::Matrix<double, N, N> L;
  if (!cholesky<N>(A, L)) {
    return 0.0;
  }
  const Eigen::Matrix<double, N, N> X = lower_triangular_inverse<N>(L);
  const double trace_inverse = X.squaredNorm();
  if (!std::isfinite(trace_inverse) || !(trace_inverse > 0.0)) {
    return 0.0;
  }
  if (inverse != nullptr) {
    *inverse = detail::lower_gram<N>(X);
  }
  return 1.0 / trace_inverse;
}

}  // namespace bondc::linalg
