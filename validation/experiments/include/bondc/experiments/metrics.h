#pragma once
/// @file
/// Figures of merit of the experiments: the RMSE of eq. (3.53) and energy
/// balances of a sampled closed loop.

#include <span>
#include <vector>

#include <Eigen/Core>

namespace bondc::experiments {

/// Root-mean-squared error of eq. (3.53): sqrt((e_1^2 + ... + e_l^2) / l)
/// over the l control cycles' errors e_k (Euclidean norms, >= 0). 0 for an
/// empty series.
[[nodiscard]] double rmse(std::span<const double> errors) noexcept;

/// Work done on the robot by a joint torque held constant over a sample
/// period (zero-order hold) while the joints move from q_begin to q_end:
/// int tau^T qd dt = tau^T (q_end - q_begin), exactly, J.
[[nodiscard]] double held_torque_work(const Eigen::VectorXd& tau, const Eigen::VectorXd& q_begin,
                                      const Eigen::VectorXd& q_end) noexcept;

/// The energy balance of a sampled closed loop, one value per sample k:
///   balance_k = sum_{j<k} supplied_j - (storage_k - storage_0),
/// with supplied_j the energy a subsystem received over period j and
/// storage_k its stored energy at sample k. For the controller (issue 6):
/// supplied_j = -tau_j^T (q_{j+1} - q_j), the energy it received from the
/// robot, and storage its virtual storage: the balance is the energy it
/// dissipated, >= 0 for a passive controller. For the plant: supplied_j =
/// the work of the held torque and storage = kinetic + gravitational +
/// device energy, and the balance is what friction and brakes dissipated
/// (0 without them, up to the integrator's error).
/// `supplied` has one entry fewer than `storage` (or as many; the last is
/// then unused).
[[nodiscard]] std::vector<double> energy_balance(std::span<const double> supplied,
                                                 std::span<const double> storage);

/// Index of the first sample at or after time `t` in the ascending `times`,
/// or times.size().
[[nodiscard]] std::size_t first_sample_at(std::span<const double> times, double t) noexcept;

}  // namespace bondc::experiments
