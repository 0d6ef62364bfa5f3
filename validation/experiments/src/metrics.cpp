#include "bondc/experiments/metrics.h"

#include <algorithm>
#include <cmath>

namespace bondc::experiments {

double rmse(std::span<const double> errors) noexcept {
  if (errors.empty()) {
    return 0.0;
  }
  double sum = 0.0;
  for (const double e : errors) {
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(errors.size()));
}

double held_torque_work(const Eigen::VectorXd& tau, const Eigen::VectorXd& q_begin,
                        const Eigen::VectorXd& q_end) noexcept {
  return tau.dot(q_end - q_begin);
}

std::vector<double> energy_balance(std::span<const double> supplied,
                                   std::span<const double> storage) {
  std::vector<double> balance;
  balance.reserve(storage.size());
  double received = 0.0;
  for (std::size_t k = 0; k < storage.size(); ++k) {
    balance.push_back(received - (storage[k] - storage[0]));
    if (k < supplied.size()) {
      received += supplied[k];
    }
  }
  return balance;
}

std::size_t first_sample_at(std::span<const double> times, double t) noexcept {
  return static_cast<std::size_t>(std::lower_bound(times.begin(), times.end(), t) - times.begin());
}

}  // namespace bondc::experiments
