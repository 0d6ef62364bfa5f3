#pragma once
// Textbook evaluations of the dissertation's formulas with dynamic-size
// Eigen, the references the kernel tests compare with.

#include <Eigen/Dense>

namespace bondc::control::test {

// N = I - J^T Jbar^T with Jbar = M^-1 J^T (J M^-1 J^T)^-1 (eqs. 3.13, 3.15),
// the inverse taken by LU: for a full-rank J (the rows the task controls).
inline Eigen::MatrixXd textbook_projector(const Eigen::MatrixXd& J, const Eigen::MatrixXd& M_inv) {
  const Eigen::MatrixXd J_bar = M_inv * J.transpose() * (J * M_inv * J.transpose()).inverse();
  return Eigen::MatrixXd::Identity(J.cols(), J.cols()) - J.transpose() * J_bar.transpose();
}

}  // namespace bondc::control::test
