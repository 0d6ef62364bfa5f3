#pragma once
// Textbook evaluations of the dissertation's formulas with dynamic-size
// Eigen, the references the kernel tests compare with, and the dynamic-size
// decompositions their direct evaluations use. None of them calls a
// controller kernel.
//
// Defined once, not inline (textbook.cpp): g++'s time per
// file grows faster than linearly with the number of Eigen instantiations in
// it, and each of these decompositions instantiated in every test file was
// most of the build time of the tests (docs/benchmarks.md, "Build time").

#include <Eigen/Core>

namespace bondc::control::test {

// N = I - J^T Jbar^T with Jbar = M^-1 J^T (J M^-1 J^T)^-1 (eqs. 3.13, 3.15),
// the inverse taken by LU: for a full-rank J (the rows the task controls).
Eigen::MatrixXd textbook_projector(const Eigen::MatrixXd& J, const Eigen::MatrixXd& M_inv);

// A^-1 by LU with partial pivoting (Eigen's MatrixBase::inverse()).
Eigen::MatrixXd lu_inverse(const Eigen::MatrixXd& A);

// The principal square root of A by the Denman-Beavers iteration (matrix
// inverses only, not an eigen-decomposition); A must have no eigenvalue on
// the closed negative real axis.
Eigen::MatrixXd principal_sqrt(const Eigen::MatrixXd& A);

// Eigen-decomposition of a symmetric A (Eigen's SelfAdjointEigenSolver, which
// reads the lower triangle): eigenvalues ascending, eigenvectors as columns.
struct SymmetricEigen {
  Eigen::VectorXd values;
  Eigen::MatrixXd vectors;
};
SymmetricEigen symmetric_eigen(const Eigen::MatrixXd& A);

// The smallest eigenvalue of the symmetric part (A + A^T) / 2.
double min_eigenvalue(const Eigen::MatrixXd& A);

// An orthonormal basis of A's row space: the first rank(A) right singular
// vectors of a JacobiSVD with full V (rank at Eigen's default threshold).
Eigen::MatrixXd row_space_basis(const Eigen::MatrixXd& A);

// The Moore-Penrose inverse by Eigen's complete orthogonal decomposition.
Eigen::MatrixXd cod_pseudo_inverse(const Eigen::MatrixXd& A);

}  // namespace bondc::control::test
