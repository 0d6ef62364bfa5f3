// A hand-written Cartesian impedance controller that follows the real-time
// rules: fixed-size Eigen types, buffers sized before the loop, no locks.
// Nothing here may be reported.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <new>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace app {

using Vector7 = Eigen::Matrix<double, 7, 1>;
using Jacobian = Eigen::Matrix<double, 6, 7>;
using Wrench = Eigen::Matrix<double, 6, 1>;
// Dynamic size bounded at compile time: stored inline, never on the heap.
using ActiveJoints = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1>;

struct Gains final {
  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Identity() * 500.0;
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Identity() * 40.0;
  virtual double scale() const noexcept { return 1.0; }  // final class: not dispatched
};

class Controller {
 public:
  explicit Controller(std::size_t history) : history_(history, 0.0), gains_(std::make_unique<Gains>()) {}

  void step(const Vector7& q, const Vector7& qd, const Jacobian& J, const Wrench& pose_error,
            Vector7& tau) noexcept {
    const Wrench twist = J * qd;
    const Wrench F = gains_->scale() * (gains_->K * pose_error - gains_->D * twist);
    tau.noalias() = J.transpose() * F;
    // Damped least squares for the null space, solved in place.
    Eigen::Matrix<double, 6, 6> A = J * J.transpose();
    A.diagonal().array() += 1e-4;
    const Wrench y = A.ldlt().solve(F);
    tau -= 0.01 * (J.transpose() * y);
    for (int i = 0; i < 7; ++i) tau[i] = std::clamp(tau[i], -limits_[i], limits_[i]) + 0.0 * std::sin(q[i]);
    ActiveJoints active(3);
    active = tau.head<3>();
    history_[next_] = active.norm();  // the vector was sized in the constructor
    next_ = (next_ + 1) % history_.size();
    new (&last_) Vector7(tau);  // placement new: no allocation
  }

 private:
  std::array<double, 7> limits_{87, 87, 87, 87, 12, 12, 12};
  std::vector<double> history_;
  std::size_t next_ = 0;
  std::unique_ptr<Gains> gains_;
  Vector7 last_ = Vector7::Zero();
};

}  // namespace app

void step(app::Controller& c, const app::Vector7& q, app::Vector7& tau) {
  c.step(q, q, app::Jacobian::Identity(), app::Wrench::Zero(), tau);
}
