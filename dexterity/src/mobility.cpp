#include "bondc/dexterity/mobility.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace bondc::dexterity {

SymmetricEigen3 symmetric_eigen(const Eigen::Matrix3d& A) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A);
  SymmetricEigen3 e{eig.eigenvalues(), eig.eigenvectors()};
  for (int k = 0; k < 3; ++k) {
    e.vectors.col(k) = with_positive_lead(e.vectors.col(k));
  }
  return e;
}

spatial::Matrix6 killing_form() {
  spatial::Matrix6 M_K = spatial::Matrix6::Zero();
  M_K.bottomRightCorner<3, 3>().setIdentity();
  return M_K;
}

spatial::Matrix6 hyperbolic_form() {
  spatial::Matrix6 M_H = spatial::Matrix6::Zero();
  M_H.topRightCorner<3, 3>().setIdentity();
  M_H.bottomLeftCorner<3, 3>().setIdentity();
  return M_H;
}

Eigen::Matrix3d rotational_block(const spatial::Matrix6& Lambda_inv) {
  // eq. (2.22): (Lambda_eps^-1)^k_i = (Lambda^-1)^kj (M_K)_ij. The contraction
  // keeps the columns of the angular slots; of those, the coupling block
  // (rows v) is dropped (maximum decoupling, sec. 2.3).
  const spatial::Matrix6 contracted = Lambda_inv * killing_form();
  return contracted.bottomRightCorner<3, 3>();
}

Eigen::Matrix3d translational_block(const spatial::Matrix6& Lambda_inv) {
  // eq. (2.24): Lambda_bar^-1 = Lambda^-1 M_H swaps the slots; eq. (2.25):
  // contracting with M_K leaves the linear-linear part in one block.
  const spatial::Matrix6 contracted = (Lambda_inv * hyperbolic_form()) * killing_form();
  return contracted.topRightCorner<3, 3>();
}

std::optional<spatial::Matrix6> mobility_tensor(const Jacobian& J, const Eigen::MatrixXd& M) {
  const Eigen::LLT<Eigen::MatrixXd> llt(M);
  if (llt.info() != Eigen::Success) {
    return std::nullopt;
  }
  // J M^-1 J^T = (L^-1 J^T)^T (L^-1 J^T) with M = L L^T: symmetric by construction.
  const Eigen::MatrixXd A = llt.matrixL().solve(J.transpose());
  return spatial::Matrix6(A.transpose() * A);
}

std::optional<Mobility> analyse_mobility(const Jacobian& J, const Eigen::MatrixXd& M,
                                         double tolerance) {
  const std::optional<spatial::Matrix6> Lambda_inv = mobility_tensor(J, M);
  if (!Lambda_inv) {
    return std::nullopt;
  }
  Mobility m;
  m.Lambda_inv = *Lambda_inv;
  m.Lambda_eps_inv = rotational_block(m.Lambda_inv);
  m.Lambda_p_inv = translational_block(m.Lambda_inv);
  m.rotational = symmetric_eigen(m.Lambda_eps_inv);
  m.translational = symmetric_eigen(m.Lambda_p_inv);
  m.rank = analyse_rank(m.Lambda_inv, static_cast<int>(J.cols()), tolerance);
  return m;
}

ReflectedMass reflected_mass(const Eigen::Matrix3d& block, const Eigen::Vector3d& u,
                             double tolerance) {
  const Eigen::Vector3d n = u.normalized();
  const double mobility = n.dot(block * n);
  const double largest = symmetric_eigen(block).values[2];
  if (!(mobility > tolerance * largest)) {
    return ReflectedMass{0.0, true};
  }
  return ReflectedMass{1.0 / mobility, false};
}

}  // namespace bondc::dexterity
