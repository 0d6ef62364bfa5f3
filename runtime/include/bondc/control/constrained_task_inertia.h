#pragma once
/// @file
/// Constrained task inertias and the rotational stiffness scaling of
/// sec. 3.4.2 (eqs. 3.27-3.33).

#include <cmath>

#include <Eigen/Core>

#include "bondc/control/principal_stiffness_scaling.h"
#include "bondc/control/task_inertia.h"

namespace bondc::control {

/// Eccentricity threshold b of eq. (3.29) of experiment 2 (table F.2). The
/// dissertation chose it high on purpose, to provoke the passivity check,
/// and proposes b > 2 for users (sec. 3.5.2).
inline constexpr double kDefaultEccentricity = 1400.0;

/// Scales the rotational stiffness `K_eps` (N m) of task i along the
/// principal directions u_r of `lambda_eps_c_inv` = Lambda_eps^{ic}(q)^-1
/// (1/(kg m^2), the rotational block of ConsistentTask::lambda_c_inv).
///
/// The constrained task inertia along u_r is I_r = (u_r^T
/// Lambda_eps^{ic,-1} u_r)^-1 (eq. 3.28) and I_min the smallest of them;
/// there is a conflict when I_r > b I_min (eq. 3.29), and the stiffness about
/// u_r is scaled by mu_r = b I_min / I_r (eq. 3.31), else by 1, i.e. mu_r =
/// min(1, b m_r / m_max) in mobilities m = 1/I. A direction with mobility at
/// most `tolerance` times the largest of `reference_eps_inv` is unbounded,
/// mu_r = 0 (I_r = +infinity); when all three are, I_min is unbounded too and
/// every mu_r is 0. `b` must exceed 1.
[[nodiscard]] inline PrincipalStiffnessScaling constrained_task_inertia(
    const Eigen::Matrix3d& lambda_eps_c_inv, const Eigen::Matrix3d& reference_eps_inv, const Eigen::Matrix3d& K_eps,
    double b = kDefaultEccentricity, double tolerance = kRankTolerance) noexcept {
  if (!(b > 1.0) || !std::isfinite(b)) {
    return detail::invalid_scaling();
  }
  return detail::principal_scaling(lambda_eps_c_inv, reference_eps_inv, K_eps, tolerance,
                                   [b](const PrincipalStiffnessScaling& s, int r) {
                                     // mobilities[0] is the largest (1 / I_min), bounded
                                     // whenever direction r is.
                                     return b * s.mobilities[r] / s.mobilities[0];  // eq. (3.31)
                                   });
}

}  // namespace bondc::control
