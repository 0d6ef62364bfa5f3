#pragma once
/// @file
/// The hierarchical passivity check of sec. 3.4.6 and fig. 3.8, sampled at
/// the control period: stiffness increases are admitted only while the
/// energy the dampers dissipated covers them, and the lowest-priority
/// subsystem is the first to be held at its previous stiffness.

#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "bondc/control/flags.h"

namespace bondc::control {

/// Which potential a subsystem's stiffness belongs to, and so how its energy
/// is counted: U_p = 1/2 dp^T K dp (eq. 3.26) or U_eps = 2 eps^T K eps
/// (eq. 3.33).
enum class SpringKind { kTranslational, kRotational };

/// What one cycle of the check decided.
template <std::size_t S>
struct PassivityCheckStep {
  /// Whether subsystem s got its candidate stiffness (else it keeps the
  /// previous one, K' = K^pre').
  std::array<bool, S> admitted{};
  /// Energy each candidate would inject at the current displacement,
  /// c x^T (K_cand - K^pre) x (J); negative for a decrease.
  std::array<double, S> requested{};
  /// Sum of the admitted requests (J): the sampled left-hand side of eq. (3.52).
  double injected = 0.0;
  /// The dissipated energy credited this cycle (J): the sampled right-hand side.
  double dissipated = 0.0;
  /// The stored budget after the cycle (J), never negative.
  double budget = 0.0;
  /// kSuspended: some increase was held back. kNonFiniteInput: a candidate
  /// or displacement was NaN/Inf (that subsystem keeps its stiffness) or the
  /// dissipated energy was (credited as 0). kClamped: a negative dissipated
  /// energy was credited as 0.
  Flags flags;
};

/// The check over S subsystems (the translational and rotational springs of
/// the subordinate tasks), index 0 the highest priority.
///
/// Sampled form of eq. (3.52): with the stiffness held over each period
/// (zero-order hold), a spring of fixed stiffness is lossless, so the energy
/// the shaping injects is exactly the jump c x^T (K_new - K_old) x at the
/// sample; the dampers' dissipation over the period (h qd^T B_q' qd by the
/// rectangle rule, or a better quadrature the caller has) pays for it. Each
/// cycle: requests of all subsystems are summed; while the sum exceeds the
/// budget plus this cycle's dissipation, the lowest-priority subsystem still
/// requesting an increase is held at its previous stiffness (fig. 3.8), then
/// the next higher one. Decreases are always admitted and credit the budget.
/// The budget keeps what was not spent, up to `budget_max` (J): 0 (the
/// default) is eq. (3.52) per period, a positive value lets dissipation of
/// earlier periods pay for an increase later, as a tank would.
///
/// Invariant: the budget never becomes negative, so over any run the
/// shaping injects at most the energy the dampers dissipated.
template <std::size_t S>
class HierarchicalPassivityCheck {
 public:
  /// Subsystems of `kinds` (priority order) starting at stiffnesses `K0`.
  HierarchicalPassivityCheck(const std::array<SpringKind, S>& kinds, const std::array<Eigen::Matrix3d, S>& K0,
                             double budget_max = 0.0) noexcept
      : K_(K0), budget_max_(std::isfinite(budget_max) && budget_max > 0.0 ? budget_max : 0.0) {
    for (std::size_t s = 0; s < S; ++s) {
      weight_[s] = kinds[s] == SpringKind::kTranslational ? 0.5 : 2.0;
      if (!K_[s].allFinite()) {
        K_[s].setZero();
      }
    }
  }

  /// One control cycle: candidate stiffnesses `K_candidate` (from the
  /// scaling of secs. 3.4.1-3.4.2), current displacements `x` (dp in m or
  /// eps, per subsystem) and the energy `dissipated` by the dampers over the
  /// last period (J, >= 0). Afterwards stiffness(s) is what to apply.
  PassivityCheckStep<S> step(const std::array<Eigen::Matrix3d, S>& K_candidate,
                             const std::array<Eigen::Vector3d, S>& x, double dissipated) noexcept {
    PassivityCheckStep<S> out;
    if (!std::isfinite(dissipated)) {
      out.flags |= Flag::kNonFiniteInput;
      dissipated = 0.0;
    } else if (dissipated < 0.0) {
      out.flags |= Flag::kClamped;
      dissipated = 0.0;
    }
    out.dissipated = dissipated;
    for (std::size_t s = 0; s < S; ++s) {
      const Eigen::Matrix3d dK = 0.5 * (K_candidate[s] + K_candidate[s].transpose()) - K_[s];
      const double request = weight_[s] * x[s].dot(dK * x[s]);
      if (!K_candidate[s].allFinite() || !x[s].allFinite() || !std::isfinite(request)) {
        out.flags |= Flag::kNonFiniteInput;  // not admitted: keeps its stiffness
        continue;
      }
      out.requested[s] = request;
      out.admitted[s] = true;
    }
    const double available = budget_ + dissipated;
    // Fig. 3.8: from the lowest priority up, hold back increases until the
    // admitted requests are covered. The sum is recomputed, not decremented,
    // so rounding cannot leave it above `available`.
    for (std::size_t s = S; s-- > 0;) {
      if (admitted_sum(out) <= available) {
        break;
      }
      if (out.admitted[s] && out.requested[s] > 0.0) {
        out.admitted[s] = false;
        out.flags |= Flag::kSuspended;
      }
    }
    out.injected = admitted_sum(out);
    for (std::size_t s = 0; s < S; ++s) {
      if (out.admitted[s]) {
        K_[s] = 0.5 * (K_candidate[s] + K_candidate[s].transpose());
      }
    }
    const double left = available - out.injected;
    budget_ = left < 0.0 ? 0.0 : (left > budget_max_ ? budget_max_ : left);
    out.budget = budget_;
    return out;
  }

  /// The stiffness subsystem `s` applies (the admitted one), previous-cycle
  /// value K^pre' for the next step.
  [[nodiscard]] const Eigen::Matrix3d& stiffness(std::size_t s) const noexcept { return K_[s]; }
  /// The stored budget (J).
  [[nodiscard]] double budget() const noexcept { return budget_; }

 private:
  static double admitted_sum(const PassivityCheckStep<S>& step) noexcept {
    double sum = 0.0;
    for (std::size_t s = 0; s < S; ++s) {
      if (step.admitted[s]) {
        sum += step.requested[s];
      }
    }
    return sum;
  }

  std::array<Eigen::Matrix3d, S> K_;
  std::array<double, S> weight_{};
  double budget_ = 0.0;
  double budget_max_;
};

}  // namespace bondc::control
