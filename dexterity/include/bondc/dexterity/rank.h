#pragma once
/// @file
/// Rank, degenerate directions and generalised inverse of a task-space
/// mobility tensor, with a test that does not depend on the task units.
///
/// A mobility tensor Lambda^-1 = J M^-1 J^T (eq. 2.18) mixes units: 1/kg
/// between forces and velocities, 1/(kg m^2) between moments and angular
/// velocities. Its singular values therefore change with the choice of metres
/// or millimetres, and so would any threshold on them. Its rank does not, and
/// neither does the rank of the Jacobi-scaled tensor C = S Lambda^-1 S with
/// S = diag(Lambda^-1)^(-1/2): C is dimensionless, has a unit diagonal, and is
/// the same for every choice of units per task axis. bondc thresholds the
/// eigenvalues of C.

#include <vector>

#include <Eigen/Core>

namespace bondc::dexterity {

/// The default threshold on the eigenvalues of the Jacobi-scaled tensor C
/// (dimensionless, in [0, rows]). Rounding leaves about 1e-15 at an exact
/// singularity; 1e-9 keeps six orders of margin and flags configurations
/// within about sqrt(1e-9) ~ 3e-5 rad of one.
inline constexpr double kRankTolerance = 1e-9;

/// `v` or -v, whichever has its largest-magnitude entry positive (the first
/// of entries within 1e-9 of the largest): a direction's sign is arbitrary,
/// and this makes reports reproducible.
[[nodiscard]] Eigen::VectorXd with_positive_lead(const Eigen::VectorXd& v);

/// What analyse_rank() found.
struct RankReport {
  /// Number of independent task directions the robot can move in.
  int rank = 0;
  /// The rank the robot has away from singularities: min(rows, n joints).
  int full_rank = 0;
  /// Eigenvalues of the Jacobi-scaled tensor C, ascending, dimensionless.
  Eigen::VectorXd scaled_eigenvalues;
  /// Unit-length co-vectors (wrench or momentum directions, (f, m) ordering
  /// for 6 rows) that produce no motion: Lambda^-1 F = 0 within the
  /// tolerance. A wrench along one is held by the structure alone. Signed
  /// by with_positive_lead().
  std::vector<Eigen::VectorXd> degenerate_directions;

  /// True when the robot has lost a direction it has elsewhere (rank below
  /// full_rank): a kinematic singularity, or a task conflict for a consistent
  /// tensor (sec. 3.3).
  [[nodiscard]] bool singular() const noexcept { return rank < full_rank; }
};

/// Rank and degenerate directions of the symmetric positive semi-definite
/// `Lambda_inv` (rows in blocks of three of one unit each: v or w), for a
/// robot with `dof` joints. A row whose diagonal entry is below `tolerance`
/// times the largest entry of `reference` in its block of three is a
/// degenerate axis itself. `reference` is the diagonal of the tensor the
/// robot would have without constraints: for a consistent tensor
/// Lambda^{ic}(q)^-1, that of J^i M^-1 J^{iT}, so that rounding noise left by
/// a nullspace projection is not mistaken for mobility.
[[nodiscard]] RankReport analyse_rank(const Eigen::MatrixXd& Lambda_inv,
                                      const Eigen::VectorXd& reference, int dof,
                                      double tolerance = kRankTolerance);

/// analyse_rank() of a tensor that is its own reference.
[[nodiscard]] RankReport analyse_rank(const Eigen::MatrixXd& Lambda_inv, int dof,
                                      double tolerance = kRankTolerance);

/// A generalised inverse Lambda = S C^+ S of `Lambda_inv`, with C^+ the
/// pseudo-inverse of the Jacobi-scaled tensor truncated at `tolerance` and
/// degenerate axes found against `reference` as in analyse_rank(). It
/// satisfies Lambda_inv Lambda Lambda_inv = Lambda_inv on the retained
/// directions and does not depend on the task units; it is the
/// (J M^-1 J^T)^-1 of eq. (3.13) that stays bounded at singularities.
[[nodiscard]] Eigen::MatrixXd generalised_inverse(const Eigen::MatrixXd& Lambda_inv,
                                                  const Eigen::VectorXd& reference,
                                                  double tolerance = kRankTolerance);

}  // namespace bondc::dexterity
