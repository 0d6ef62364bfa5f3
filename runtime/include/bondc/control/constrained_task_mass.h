#pragma once
/// @file
/// Constrained task masses and the translational stiffness scaling of
/// sec. 3.4.1 (eqs. 3.21-3.26).

#include <cmath>

#include <Eigen/Core>

#include "bondc/control/principal_stiffness_scaling.h"
#include "bondc/control/task_inertia.h"

namespace bondc::control {

/// Mass ratio a of eq. (3.22) used in both experiments (appendix F).
inline constexpr double kDefaultMassRatio = 0.3;

/// Scales the translational stiffness `K_p` (N/m) of task i along the
/// principal directions u_j of `lambda_p_c_inv` = Lambda_p^{ic}(q)^-1 (1/kg,
/// the translational block of ConsistentTask::lambda_c_inv).
///
/// The constrained task mass along u_j is m_j = (u_j^T Lambda_p^{ic,-1}
/// u_j)^-1 (eq. 3.21); there is a conflict when m_j > a m_rob (eq. 3.22), and
/// the stiffness along u_j is scaled by gamma_j = a m_rob / m_j (eq. 3.24,
/// whose m_j^rob is m^rob), else by 1. gamma_j is computed as a m_rob times
/// the mobility, so a vanishing mobility needs no division: a direction with
/// mobility at most `tolerance` times the largest mobility of
/// `reference_p_inv` (the block of Lambda^i(q)^-1, without the tasks above)
/// is unbounded, gamma_j = 0, and its mass is reported as +infinity.
/// `robot_mass` is m^rob (kg, 26.334 for the iiwa in appendix F).
[[nodiscard]] inline PrincipalStiffnessScaling constrained_task_mass(
    const Eigen::Matrix3d& lambda_p_c_inv, const Eigen::Matrix3d& reference_p_inv, const Eigen::Matrix3d& K_p,
    double robot_mass, double a = kDefaultMassRatio, double tolerance = kRankTolerance) noexcept {
  const double threshold = a * robot_mass;  // a m^rob, kg
  if (!(threshold > 0.0) || !std::isfinite(threshold)) {
    return detail::invalid_scaling();
  }
  return detail::principal_scaling(lambda_p_c_inv, reference_p_inv, K_p, tolerance,
                                   [threshold](const PrincipalStiffnessScaling& s, int j) {
                                     return threshold * s.mobilities[j];  // eq. (3.24), min(1, .) by the caller
                                   });
}

}  // namespace bondc::control
