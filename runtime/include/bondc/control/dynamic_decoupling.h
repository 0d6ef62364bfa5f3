#pragma once
/// @file
/// The non-linear dynamic decoupling of sec. 3.5 (Khatib 1987), F^ =
/// Lambda(q) F, as the modulus of a bond-graph MTF between a frame and the
/// task's spring and damper, made unit-consistent by the inertia the task is
/// to show.

#include <cmath>

#include <Eigen/Core>
#include "bondc/control/flags.h"
#include "bondc/control/task_inertia.h"
#include "bondc/control/task_rows.h"
#include "bondc/linalg/symmetric_eigen3.h"

namespace bondc::control {

/// Lambda Lambda_d^-1 with Lambda_d = diag(m_d I, I_d I), the task mass and
/// task inertia (kg, kg m^2) of the DynamicDecoupling element: the
/// wrench F of a spring and damper (N, N m) becomes the wrench Lambda
/// Lambda_d^-1 F on the frame. Under it the task moves as a body of inertia
/// Lambda_d on that spring and damper: Lambda xi' = Lambda Lambda_d^-1 F gives
/// Lambda_d xi' = F wherever Lambda is invertible. Task mass 1 kg and inertia
/// 1 kg m^2 are eq. (3.58)'s F^ = Lambda F in SI numbers.
///
/// `lambda_inv` is the frame's mobility J M^-1 J^T (6 x 6); Lambda is its
/// generalised inverse on the task's `rows`, zero elsewhere. A three-row task
/// (one unit) takes the Moore-Penrose inverse, eigenvalues at most
/// `tolerance` times the largest truncated: a wrench along a direction the
/// task cannot move (the elbow point on two joint axes, a singularity) is
/// then dropped, as J^T drops it from the plain task torque; any other
/// generalised inverse would turn it into motion along the others. A
/// six-row task mixes units, so its inverse is task_inertia()'s Jacobi-scaled
/// one, which is Moore-Penrose only in the scaled coordinates.
///
/// An m_d or I_d that is not positive and finite, or a non-finite
/// lambda_inv, gives the zero modulus (no task wrench) and kNonFiniteInput;
/// a truncated direction raises kSingular.
[[nodiscard]] inline Eigen::Matrix<double, 6, 6> decoupling_modulus(const Eigen::Matrix<double, 6, 6>& lambda_inv,
                                                                    TaskRows rows, double m_d, double I_d,
                                                                    Flags& flags,
                                                                    double tolerance = kRankTolerance) noexcept {
  const bool valid =
      std::isfinite(m_d) && m_d > 0.0 && std::isfinite(I_d) && I_d > 0.0 && lambda_inv.allFinite();
  if (!valid) {
    flags |= Flag::kNonFiniteInput;
    return Eigen::Matrix<double, 6, 6>::Zero();
  }
  Eigen::Matrix<double, 6, 6> lambda = Eigen::Matrix<double, 6, 6>::Zero();
  if (rows == TaskRows::kBoth) {
    const TaskInertia<6> inertia = task_inertia<6>(0.5 * (lambda_inv + lambda_inv.transpose()), tolerance);
    flags |= inertia.flags;
    lambda = inertia.lambda;
  } else {
    const int first = rows == TaskRows::kTranslation ? 0 : 3;
    const Eigen::Matrix3d block = lambda_inv.block<3, 3>(first, first);
    const linalg::SymmetricEigen3 eig = linalg::symmetric_eigen3(0.5 * (block + block.transpose()));
    const double largest = eig.values[2];
    Eigen::Vector3d inverted = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
      if (eig.values[k] > tolerance * largest) inverted[k] = 1.0 / eig.values[k];
    if ((inverted.array() == 0.0).any()) flags |= Flag::kSingular;
    lambda.block<3, 3>(first, first) = eig.vectors * inverted.asDiagonal() * eig.vectors.transpose();
  }
  Eigen::Matrix<double, 6, 1> inverse_inertia;
  inverse_inertia << Eigen::Vector3d::Constant(1.0 / m_d), Eigen::Vector3d::Constant(1.0 / I_d);
  return lambda * inverse_inertia.asDiagonal();
}

}  // namespace bondc::control
