#pragma once
/// @file
/// Eigen-decomposition of a symmetric 3x3 matrix at a fixed cost: no
/// iteration whose count depends on the input, no heap, no exceptions.
///
/// symmetric_eigen3() replaces Eigen::SelfAdjointEigenSolver<Matrix3d> on the
/// controllers' hot paths. It has the same conventions: the lower triangle is
/// read, the eigenvalues come in ascending order, and the eigenvectors are the
/// columns, of unit length, each with an arbitrary sign; for a repeated
/// eigenvalue they are some orthonormal basis of its eigenspace.
///
/// <h3>Method</h3>
///
/// With q = tr(A)/3 (shifted again by the rounding of its own trace) and 2^e
/// the power of two with the largest |entry| of A - qI in [2^e, 2^(e+1)),
/// B = (A - qI) / 2^e is traceless with entries below 2 in magnitude (the
/// scaling is exact). Its eigenvalues are p x with p = ||B||_F / sqrt(6) and
/// x a root of x^3 - 3x - 2r, r = det(B) / (2 p^3) in [-1, 1] (Smith 1961).
/// The root of largest |x| belongs to the eigenvalue farthest from the other
/// two; its gap to them is at least sqrt(3) p. That root is found by two
/// Newton steps from a quartic fit (within 9e-6 on r in [0, 1]; Newton's
/// error e' <= 0.87 e^2 gives 7e-11, then 4e-21) instead of Smith's acos and
/// cos, which cost more and are no more accurate. Its eigenvector v is the
/// longest cross product of two rows of B - lambda I (at least 1/sqrt(3) long
/// for ||B||_F >= 1, Lagrange's identity). The other two eigenpairs are those
/// of the 2x2 block of B on the plane orthogonal to v, diagonalised by one
/// Jacobi rotation, and the eigenvalue of v is its Rayleigh quotient. Unlike
/// the closed form of every eigenvector (Eigen's computeDirect(), whose
/// eigenvalues of a cluster are only sqrt(eps) accurate), nothing here
/// solves for a clustered eigenvalue on its own: a cluster is resolved by the
/// 2x2 rotation, which is backward stable. The cost is fixed: 5 square roots,
/// 9 divisions and about 250 other operations, whatever the input.
///
/// <h3>Accuracy</h3>
///
/// With eps = 2^-52 (std::numeric_limits<double>::epsilon()), V and lambda
/// the computed results and ||.|| the Frobenius norm, for every finite A:
///
/// - orthogonality: ||V^T V - I|| <= 16 eps;
/// - residual: ||A V - V diag(lambda)|| <= 64 eps ||A||;
/// - eigenvalues: |lambda_i - lambda_i(A)| <= 80 eps ||A|| (from the two
///   above: the residual bound on a basis that far from orthonormal);
/// - eigenvectors: the angle between v_i and the eigenspace of lambda_i(A)
///   is at most 80 eps ||A|| / gap_i, gap_i the distance from lambda_i(A)
///   to the nearest other eigenvalue (Davis-Kahan); for a cluster the same
///   holds for the subspace of its eigenvectors with the cluster's gap.
///
/// The residual bound comes from a first-order rounding analysis in units
/// of eps ||A||: 4 for the two shifts (the scaling is exact); for v, 31 at
/// most in angle (the cross product's rounding over its length,
/// |x| >= 6 p^2 / sqrt(3)), which enters the off-diagonal terms v^T B u and
/// so the residual (sqrt(2) * 31 = 44); about 11 for the 2x2 block, its
/// rotation and the Rayleigh quotient. Measured over the 10^6 matrices of
/// runtime/tests/linalg/symmetric_eigen3_test.cpp (random, repeated,
/// 1e-8-split and rank-deficient eigenvalues, scaled 1e-6 to 1e6): residual
/// at most 4.1 eps ||A||, orthogonality 6.8 eps, eigenvalues within 9 eps
/// ||A|| of the iterative solver, whose own residual there reaches
/// 8.5 eps ||A||: as accurate as it. The error is absolute, relative to
/// ||A||: an eigenvalue much smaller than ||A|| has no better relative
/// accuracy, as with Eigen's solver or LAPACK's dsyev.
///
/// <h3>Input outside the domain</h3>
///
/// Entries of any finite magnitude are handled (an exact scaling by a power
/// of two keeps the largest in [2^-500, 2^500]). An input with a NaN or an
/// infinity in its lower triangle gives `finite` false, NaN eigenvalues and
/// the identity as eigenvectors.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <Eigen/Core>

namespace bondc::linalg {

namespace detail {
/// 2^e for e in [-1022, 1023], exactly, from its bits.
[[nodiscard]] inline double power_of_two(int e) noexcept {
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + e) << 52;
  double out = 0.0;
  std::memcpy(&out, &bits, sizeof out);
  return out;
}
}  // namespace detail

/// The result of symmetric_eigen3().
struct SymmetricEigen3 {
  /// Eigenvalues, ascending; NaN for a non-finite input.
  Eigen::Vector3d values = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Eigenvectors (columns, unit length, orthogonal), in the order of
  /// `values`; the identity for a non-finite input.
  Eigen::Matrix3d vectors = Eigen::Matrix3d::Identity();
  /// False when the input held a NaN or an infinity.
  bool finite = false;
};

/// The eigen-decomposition A = V diag(values) V^T of the symmetric matrix
/// whose lower triangle is that of `A`, to the accuracy documented above.
[[nodiscard]] inline SymmetricEigen3 symmetric_eigen3(const Eigen::Matrix3d& A) noexcept {
  SymmetricEigen3 out;
  // The lower triangle: a00, a11, a22, a10, a20, a21.
  Eigen::Matrix<double, 6, 1> a;
  a << A(0, 0), A(1, 1), A(2, 2), A(1, 0), A(2, 0), A(2, 1);
  if (!a.allFinite()) {
    return out;
  }
  out.finite = true;
  // An exact power-of-two scaling keeps the sums and products below in range.
  const double amax = a.cwiseAbs().maxCoeff();
  double unscale = 1.0;
  if (amax > 0x1p500 || (amax < 0x1p-500 && amax > 0.0)) {
    a *= amax > 0x1p500 ? 0x1p-600 : 0x1p600;
    unscale = amax > 0x1p500 ? 0x1p600 : 0x1p-600;
  }
  // B = (A - qI) / m: traceless, entries in [-1, 1]. The rounding of q
  // leaves a trace of up to a few ulp(q), which for A close to qI is as
  // large as A - qI itself: a second shift removes it.
  Eigen::Matrix<double, 6, 1> b = a;
  double q = (a[0] + a[1] + a[2]) / 3.0;
  b.head<3>().array() -= q;
  const double q_rounding = b.head<3>().sum() / 3.0;
  b.head<3>().array() -= q_rounding;
  q += q_rounding;
  const double m = b.cwiseAbs().maxCoeff();
  if (!(m >= 0x1p-1000)) {
    // A = qI to far below eps ||A|| (||A|| >= 2^-500 here, or A = 0).
    out.values.setConstant(q * unscale);
    return out;
  }
  // Scaled by the power of two 2^-e with m in [2^e, 2^(e+1)): exact, no
  // division (m is normal here, e in [-1000, 501]).
  std::uint64_t bits = 0;
  std::memcpy(&bits, &m, sizeof bits);
  const int e = static_cast<int>((bits >> 52) & 0x7ffu) - 1023;
  const double inv_m = detail::power_of_two(-e), m_pow = detail::power_of_two(e);
  b *= inv_m;
  const double b00 = b[0], b11 = b[1], b22 = b[2], b10 = b[3], b20 = b[4], b21 = b[5];
  // The eigenvalue farthest from the other two: p x, x^3 - 3x - 2r = 0 (Smith).
  const double p2 = (b00 * b00 + b11 * b11 + b22 * b22 + 2.0 * (b10 * b10 + b20 * b20 + b21 * b21)) / 6.0;
  const double p = std::sqrt(p2);
  const double det = b00 * (b11 * b22 - b21 * b21) - b10 * (b10 * b22 - b21 * b20) + b20 * (b10 * b21 - b11 * b20);
  const double r_signed = det / (2.0 * p2 * p);
  const double r = std::fmin(std::fabs(r_signed), 1.0);
  // x = 2 cos(acos(r) / 3) in [sqrt(3), 2], where x^3 - 3x - 2r is convex
  // and increasing: Newton converges from either side, e' <= 0.87 e^2.
  double x = 1.7320597067184371 +
             r * (0.33285803676305065 +
                  r * (-0.092010522725999772 + r * (0.035284729793068605 - 0.0081988109219035092 * r)));
  for (int k = 0; k < 2; ++k) {
    x -= ((x * x - 3.0) * x - 2.0 * r) / (3.0 * (x * x - 1.0));
  }
  const double lambda = std::copysign(p * x, r_signed);
  // Its eigenvector: the longest cross product of two rows of B - lambda I.
  const double c00 = b00 - lambda, c11 = b11 - lambda, c22 = b22 - lambda;
  const double x01a = b10 * b21 - b20 * c11, x01b = b20 * b10 - c00 * b21, x01c = c00 * c11 - b10 * b10;
  const double x02a = b10 * c22 - b20 * b21, x02b = b20 * b20 - c00 * c22, x02c = c00 * b21 - b10 * b20;
  const double x12a = c11 * c22 - b21 * b21, x12b = b21 * b20 - b10 * c22, x12c = b10 * b21 - c11 * b20;
  const double n01 = x01a * x01a + x01b * x01b + x01c * x01c;
  const double n02 = x02a * x02a + x02b * x02b + x02c * x02c;
  const double n12 = x12a * x12a + x12b * x12b + x12c * x12c;
  const bool take01 = n01 >= n02 && n01 >= n12;
  const bool take02 = !take01 && n02 >= n12;
  const double nv = take01 ? n01 : (take02 ? n02 : n12);
  double v0 = take01 ? x01a : (take02 ? x02a : x12a);
  double v1 = take01 ? x01b : (take02 ? x02b : x12b);
  double v2 = take01 ? x01c : (take02 ? x02c : x12c);
  // A basis (u, w) of the plane orthogonal to v: u = v x e_k for the axis k
  // of v's smallest component (|u| >= sqrt(2/3) |v|), w = v x u. The three
  // are normalised together: one division for both square roots.
  const double f0 = std::fabs(v0), f1 = std::fabs(v1), f2 = std::fabs(v2);
  const bool axis0 = f0 <= f1 && f0 <= f2;
  const bool axis1 = !axis0 && f1 <= f2;
  double u0 = axis0 ? 0.0 : (axis1 ? -v2 : v1);
  double u1 = axis0 ? v2 : (axis1 ? 0.0 : -v0);
  double u2 = axis0 ? -v1 : (axis1 ? v0 : 0.0);
  const double length_v = std::sqrt(nv), length_u = std::sqrt(u0 * u0 + u1 * u1 + u2 * u2);
  const double inv_vu = 1.0 / (length_v * length_u);
  double w0 = v1 * u2 - v2 * u1, w1 = v2 * u0 - v0 * u2, w2 = v0 * u1 - v1 * u0;
  w0 *= inv_vu;
  w1 *= inv_vu;
  w2 *= inv_vu;
  const double inv_v = inv_vu * length_u, inv_u = inv_vu * length_v;
  v0 *= inv_v;
  v1 *= inv_v;
  v2 *= inv_v;
  u0 *= inv_u;
  u1 *= inv_u;
  u2 *= inv_u;
  // B restricted to the plane, and v's Rayleigh quotient.
  const double Bu0 = b00 * u0 + b10 * u1 + b20 * u2, Bu1 = b10 * u0 + b11 * u1 + b21 * u2,
               Bu2 = b20 * u0 + b21 * u1 + b22 * u2;
  const double Bw0 = b00 * w0 + b10 * w1 + b20 * w2, Bw1 = b10 * w0 + b11 * w1 + b21 * w2,
               Bw2 = b20 * w0 + b21 * w1 + b22 * w2;
  const double Bv0 = b00 * v0 + b10 * v1 + b20 * v2, Bv1 = b10 * v0 + b11 * v1 + b21 * v2,
               Bv2 = b20 * v0 + b21 * v1 + b22 * v2;
  const double muu = u0 * Bu0 + u1 * Bu1 + u2 * Bu2;
  const double mww = w0 * Bw0 + w1 * Bw1 + w2 * Bw2;
  const double muw = 0.5 * ((u0 * Bw0 + u1 * Bw1 + u2 * Bw2) + (w0 * Bu0 + w1 * Bu1 + w2 * Bu2));
  const double mvv = v0 * Bv0 + v1 * Bv1 + v2 * Bv2;
  // One Jacobi rotation diagonalises the 2x2 block (Golub and Van Loan,
  // sym.schur2), the smaller of the two angles: with d = mww - muu and
  // h = sqrt(d^2 + 4 muw^2), t = tan(phi) = sign(d) 2 muw / (|d| + h) and
  // cos(phi)^2 = (h + |d|) / (2h).
  const double d = mww - muu, abs_d = std::fabs(d), twice_muw = 2.0 * muw;
  const double h = std::sqrt(d * d + twice_muw * twice_muw);
  double t = 0.0, c = 1.0;
  if (h > 0.0) {
    t = (d >= 0.0 ? twice_muw : -twice_muw) / (abs_d + h);
    c = std::sqrt((h + abs_d) / (2.0 * h));
  }
  const double s = t * c;
  double mu[3] = {mvv, muu - t * muw, mww + t * muw};
  Eigen::Matrix3d& V = out.vectors;
  V << v0, c * u0 - s * w0, s * u0 + c * w0,  //
      v1, c * u1 - s * w1, s * u1 + c * w1,   //
      v2, c * u2 - s * w2, s * u2 + c * w2;
  const auto order = [&](int i, int j) {
    if (mu[j] < mu[i]) {
      const double swap = mu[i];
      mu[i] = mu[j];
      mu[j] = swap;
      V.col(i).swap(V.col(j));
    }
  };
  order(0, 1);
  order(0, 2);
  order(1, 2);
  for (int i = 0; i < 3; ++i) {
    out.values[i] = (q + m_pow * mu[i]) * unscale;
  }
  return out;
}

}  // namespace bondc::linalg
