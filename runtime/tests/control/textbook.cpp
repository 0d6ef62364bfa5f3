// The dynamic-size references of textbook.h.

#include "textbook.h"

#include <limits>

#include <Eigen/Dense>

namespace bondc::control::test {

Eigen::MatrixXd textbook_projector(const Eigen::MatrixXd& J, const Eigen::MatrixXd& M_inv) {
  const Eigen::MatrixXd J_bar = M_inv * J.transpose() * (J * M_inv * J.transpose()).inverse();
  return Eigen::MatrixXd::Identity(J.cols(), J.cols()) - J.transpose() * J_bar.transpose();
}

Eigen::MatrixXd lu_inverse(const Eigen::MatrixXd& A) { return A.inverse(); }

// Denman-Beavers iteration (Higham, Functions of Matrices, eq. 6.15):
// Y <- (Y + Z^-1) / 2, Z <- (Z + Y^-1) / 2 from Y = A, Z = I converges
// quadratically to A^(1/2) (and Z to A^(-1/2)); stopped when a step changes
// Y by less than the rounding of Y itself.
Eigen::MatrixXd principal_sqrt(const Eigen::MatrixXd& A) {
  Eigen::MatrixXd Y = A;
  Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  for (int k = 0; k < 100; ++k) {
    const Eigen::MatrixXd Y_next = 0.5 * (Y + lu_inverse(Z));
    Z = 0.5 * (Z + lu_inverse(Y));
    const double step = (Y_next - Y).norm();
    Y = Y_next;
    if (step <= 4.0 * std::numeric_limits<double>::epsilon() * Y.norm()) break;
  }
  return Y;
}

SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& A) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> e(A);
  return {e.eigenvalues(), e.eigenvectors()};
}

double min_eigenvalue(const Eigen::MatrixXd& A) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (A + A.transpose())).eigenvalues()[0];
}

Eigen::MatrixXd row_space_basis(const Eigen::MatrixXd& A) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
  return svd.matrixV().leftCols(svd.rank());
}

Eigen::MatrixXd cod_pseudo_inverse(const Eigen::MatrixXd& A) {
  return Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(A).pseudoInverse();
}

}  // namespace bondc::control::test
