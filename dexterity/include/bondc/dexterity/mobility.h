#pragma once
/// @file
/// The mobility tensor Lambda^-1 = J M^-1 J^T of a task frame (eq. 2.18), its
/// rotational and translational parts (eqs. 2.22, 2.24-2.25), the dexterity
/// ellipsoids and the reflected mass along a direction (eq. 2.27).
///
/// Lambda^-1 maps a task momentum (or impulse) co-vector (f, m) to the twist
/// (v, w) it produces: it is an admittance, invariant to the choice of joint
/// coordinates (appendix A.2), unlike J J^T. Its blocks carry 1/kg (v-f),
/// 1/(kg m) (coupling) and 1/(kg m^2) (w-m).

#include <optional>
#include <string>

#include <Eigen/Core>

#include "bondc/dexterity/data.h"
#include "bondc/dexterity/rank.h"
#include "bondc/spatial/twist.h"

namespace bondc::dexterity {

/// The eigen-decomposition of a symmetric 3x3 tensor: eigenvalues ascending,
/// unit eigenvectors in the columns, each signed as with_positive_lead().
struct SymmetricEigen3 {
  /// Eigenvalues, ascending.
  Eigen::Vector3d values = Eigen::Vector3d::Zero();
  /// Eigenvectors, column k for values[k].
  Eigen::Matrix3d vectors = Eigen::Matrix3d::Identity();
};

/// Decomposes a symmetric 3x3 tensor (the upper triangle is read).
[[nodiscard]] SymmetricEigen3 symmetric_eigen(const Eigen::Matrix3d& A);

/// The Killing form M_K of se(3) with gamma = 1 (eq. 2.5): diag(0, I), the
/// standard bi-invariant metric on SO(3).
[[nodiscard]] spatial::Matrix6 killing_form();

/// The hyperbolic form M_H of se(3) with beta = 1 (eq. 2.5): [[0, I], [I, 0]].
[[nodiscard]] spatial::Matrix6 hyperbolic_form();

/// Lambda_eps,3D^-1: the one non-zero 3x3 block of the contraction
/// Lambda^-1 M_K (eq. 2.22), coupling terms dropped as in sec. 2.3. Maps an
/// angular momentum (N m s) to the angular velocity it produces (eq. 2.23);
/// 1/(kg m^2). With the hybrid Jacobian it is the same for every frame on one
/// body (appendix A.4).
[[nodiscard]] Eigen::Matrix3d rotational_block(const spatial::Matrix6& Lambda_inv);

/// Lambda_p,3D^-1: the one non-zero 3x3 block of the contraction
/// (Lambda^-1 M_H) M_K (eqs. 2.24-2.25). Maps a linear momentum (N s) to the
/// velocity it produces (eq. 2.26); 1/kg. It depends on the frame's origin.
[[nodiscard]] Eigen::Matrix3d translational_block(const spatial::Matrix6& Lambda_inv);

/// The mobility tensor of one frame and what chapter 2 reads from it.
struct Mobility {
  /// Lambda^-1 = J M^-1 J^T (eq. 2.18), (v, w) x (f, m).
  spatial::Matrix6 Lambda_inv = spatial::Matrix6::Zero();
  /// Lambda_eps,3D^-1 (eq. 2.22), 1/(kg m^2).
  Eigen::Matrix3d Lambda_eps_inv = Eigen::Matrix3d::Zero();
  /// Lambda_p,3D^-1 (eqs. 2.24-2.25), 1/kg.
  Eigen::Matrix3d Lambda_p_inv = Eigen::Matrix3d::Zero();
  /// The rotational dynamic dexterity ellipsoid (fig. 2.6): semi-axes along
  /// the eigenvectors of Lambda_eps^-1 with the eigenvalues as lengths.
  SymmetricEigen3 rotational;
  /// The same for Lambda_p^-1 (translational; frame-dependent).
  SymmetricEigen3 translational;
  /// Rank of Lambda^-1 and the wrench directions that produce no motion.
  RankReport rank;
};

/// Lambda^-1 = J M^-1 J^T for a 6 x n Jacobian and the n x n mass matrix in
/// the same joint coordinates, or nullopt when M is not positive definite.
[[nodiscard]] std::optional<spatial::Matrix6> mobility_tensor(const Jacobian& J,
                                                              const Eigen::MatrixXd& M);

/// Lambda^-1, its blocks, ellipsoids and rank. nullopt when M is not positive
/// definite (a body without mass or inertia on a joint's subtree).
[[nodiscard]] std::optional<Mobility> analyse_mobility(const Jacobian& J, const Eigen::MatrixXd& M,
                                                       double tolerance = kRankTolerance);

/// The mass that counteracts a linear momentum along a direction (eq. 2.27).
struct ReflectedMass {
  /// m_u = (u^T Lambda_p^-1 u)^-1, kg; 0 when unbounded.
  double value = 0.0;
  /// True when u^T Lambda_p^-1 u is below tolerance times the largest
  /// eigenvalue of Lambda_p^-1: the robot cannot move along u (a singular
  /// direction), and the mass is unbounded rather than a number.
  bool unbounded = false;
};

/// m_u along `u` (normalised here; must not be zero) for a 3x3 block such as
/// Lambda_p^-1 (eq. 2.27), or the constrained task mass or inertia of eqs.
/// (3.21) and (3.28) for a consistent block.
[[nodiscard]] ReflectedMass reflected_mass(const Eigen::Matrix3d& block, const Eigen::Vector3d& u,
                                           double tolerance = kRankTolerance);

}  // namespace bondc::dexterity
