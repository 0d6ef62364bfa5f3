#include "bondc/dexterity/rank.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace bondc::dexterity {

namespace {

// The Jacobi scaling of a tensor and the eigen-decomposition of C = S L S.
struct ScaledTensor {
  Eigen::VectorXd s;          // diagonal of S; 0 on degenerate axes
  Eigen::VectorXd values;     // eigenvalues of C, ascending
  Eigen::MatrixXd vectors;    // eigenvectors of C (columns)
};

ScaledTensor scale(const Eigen::MatrixXd& L, const Eigen::VectorXd& reference, double tolerance) {
  const Eigen::Index n = L.rows();
  ScaledTensor t;
  t.s = Eigen::VectorXd::Zero(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    // The largest reference entry among the (same-unit) block of three.
    const Eigen::Index first = i - i % 3;
    const double block_max = reference.segment(first, std::min<Eigen::Index>(3, n - first)).maxCoeff();
    if (L(i, i) > tolerance * block_max && L(i, i) > 0.0) {
      t.s[i] = 1.0 / std::sqrt(L(i, i));
    }
  }
  const Eigen::MatrixXd C = t.s.asDiagonal() * L * t.s.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
  t.values = eig.eigenvalues();
  t.vectors = eig.eigenvectors();
  return t;
}

}  // namespace

Eigen::VectorXd with_positive_lead(const Eigen::VectorXd& v) {
  const double largest = v.cwiseAbs().maxCoeff();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::abs(v[i]) >= largest - 1e-9) {
      return v[i] < 0.0 ? Eigen::VectorXd(-v) : v;
    }
  }
  return v;
}

RankReport analyse_rank(const Eigen::MatrixXd& Lambda_inv, int dof, double tolerance) {
  return analyse_rank(Lambda_inv, Lambda_inv.diagonal(), dof, tolerance);
}

RankReport analyse_rank(const Eigen::MatrixXd& Lambda_inv, const Eigen::VectorXd& reference, int dof,
                        double tolerance) {
  const ScaledTensor t = scale(Lambda_inv, reference, tolerance);
  RankReport r;
  r.full_rank = std::min(static_cast<int>(Lambda_inv.rows()), dof);
  r.scaled_eigenvalues = t.values;
  for (Eigen::Index k = 0; k < t.values.size(); ++k) {
    if (t.values[k] > tolerance) {
      ++r.rank;
      continue;
    }
    // F = S y has Lambda^-1 F = S^-1 C y = 0; on a degenerate axis (s = 0)
    // the axis itself is the direction.
    Eigen::VectorXd F = t.vectors.col(k);
    for (Eigen::Index i = 0; i < F.size(); ++i) {
      F[i] *= t.s[i] > 0.0 ? t.s[i] : 1.0;
    }
    r.degenerate_directions.push_back(with_positive_lead(F.normalized()));
  }
  return r;
}

Eigen::MatrixXd generalised_inverse(const Eigen::MatrixXd& Lambda_inv, const Eigen::VectorXd& reference,
                                    double tolerance) {
  const ScaledTensor t = scale(Lambda_inv, reference, tolerance);
  Eigen::VectorXd inverted = Eigen::VectorXd::Zero(t.values.size());
  for (Eigen::Index k = 0; k < t.values.size(); ++k) {
    if (t.values[k] > tolerance) {
      inverted[k] = 1.0 / t.values[k];
    }
  }
  const Eigen::MatrixXd C_plus = t.vectors * inverted.asDiagonal() * t.vectors.transpose();
  return t.s.asDiagonal() * C_plus * t.s.asDiagonal();
}

}  // namespace bondc::dexterity
