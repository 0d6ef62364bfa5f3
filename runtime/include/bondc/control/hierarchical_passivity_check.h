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
  /// The part of each subsystem's step from its previous stiffness K^pre'
  /// to its candidate that was admitted, in [0, 1]: 1 the candidate, 0 held
  /// at K^pre' (fig. 3.8), in between the increase the energy at hand
  /// covers: K' = K^pre' + fraction (K_cand - K^pre').
  std::array<double, S> fraction{};
  /// Energy each full candidate would inject at the current displacement,
  /// c x^T (K_cand - K^pre) x (J); negative for a decrease.
  std::array<double, S> requested{};
  /// Sum of the admitted parts of the requests (J): the sampled left-hand
  /// side of eq. (3.52).
  double injected = 0.0;
  /// The dissipated energy credited this cycle (J): the sampled right-hand side.
  double dissipated = 0.0;
  /// The stored budget after the cycle (J), never negative.
  double budget = 0.0;
  /// kSuspended: some increase was held back (in part or whole). kNonFiniteInput: a candidate
  /// or displacement was NaN/Inf (that subsystem keeps its stiffness) or the
  /// dissipated energy was (credited as 0). kClamped: a negative dissipated
  /// energy was credited as 0.
  Flags flags;
};

namespace detail {

/// The stiffnesses of S shaped subsystems and the bookkeeping both guards
/// share: each cycle, the energy every candidate would inject, the
/// hierarchical admission of fig. 3.8, and the commit of the admitted ones.
template <std::size_t S>
class ShapedStiffnesses {
 public:
  ShapedStiffnesses(const std::array<SpringKind, S>& kinds, const std::array<Eigen::Matrix3d, S>& K0) noexcept
      : K_(K0) {
    for (std::size_t s = 0; s < S; ++s) {
      weight_[s] = kinds[s] == SpringKind::kTranslational ? 0.5 : 2.0;
      if (!K_[s].allFinite()) {
        K_[s].setZero();
      }
    }
  }

  /// The requests c x^T (K_cand - K^pre) x of every subsystem, each admitted
  /// in full for now; a non-finite candidate or displacement is not (it
  /// keeps its stiffness).
  [[nodiscard]] PassivityCheckStep<S> requests(const std::array<Eigen::Matrix3d, S>& K_candidate,
                                               const std::array<Eigen::Vector3d, S>& x) const noexcept {
    PassivityCheckStep<S> out;
    for (std::size_t s = 0; s < S; ++s) {
      const Eigen::Matrix3d dK = 0.5 * (K_candidate[s] + K_candidate[s].transpose()) - K_[s];
      const double request = weight_[s] * x[s].dot(dK * x[s]);
      if (!K_candidate[s].allFinite() || !x[s].allFinite() || !std::isfinite(request)) {
        out.flags |= Flag::kNonFiniteInput;
        continue;
      }
      out.requested[s] = request;
      out.fraction[s] = 1.0;
    }
    return out;
  }

  /// Fig. 3.8: from the lowest priority up, cut back increases until the
  /// admitted energy is covered by `available` (J). A subsystem gives up
  /// only as much of its step as the excess needs, so a stiffness that was
  /// held creeps back up as dissipation allows instead of waiting for one
  /// period's dissipation to cover the whole backlog (docs/design.md).
  static void admit(PassivityCheckStep<S>& out, double available) noexcept {
    double excess = -available;
    for (std::size_t s = 0; s < S; ++s) {
      excess += out.fraction[s] * out.requested[s];
    }
    for (std::size_t s = S; s-- > 0 && excess > 0.0;) {
      if (out.fraction[s] > 0.0 && out.requested[s] > 0.0) {
        const double cut = out.requested[s] < excess ? out.requested[s] : excess;
        out.fraction[s] = (out.requested[s] - cut) / out.requested[s];
        excess -= cut;
        out.flags |= Flag::kSuspended;
      }
    }
    out.injected = 0.0;
    for (std::size_t s = 0; s < S; ++s) {
      out.injected += out.fraction[s] * out.requested[s];
    }
  }

  /// Applies the admitted parts of the candidates.
  void commit(const PassivityCheckStep<S>& out, const std::array<Eigen::Matrix3d, S>& K_candidate) noexcept {
    for (std::size_t s = 0; s < S; ++s) {
      if (out.fraction[s] > 0.0) {
        K_[s] += out.fraction[s] * (0.5 * (K_candidate[s] + K_candidate[s].transpose()) - K_[s]);
      }
    }
  }

  [[nodiscard]] const Eigen::Matrix3d& stiffness(std::size_t s) const noexcept { return K_[s]; }

 private:
  std::array<Eigen::Matrix3d, S> K_;
  std::array<double, S> weight_{};
};

}  // namespace detail

/// The check over S subsystems (the translational and rotational springs of
/// the subordinate tasks), index 0 the highest priority.
///
/// Sampled form of eq. (3.52): with the stiffness held over each period
/// (zero-order hold), a spring of fixed stiffness is lossless, so the energy
/// the shaping injects is exactly the jump c x^T (K_new - K_old) x at the
/// sample; the dampers' dissipation over the period (h qd^T B_q' qd by the
/// rectangle rule, or a better quadrature the caller has) pays for it. Each
/// cycle: requests of all subsystems are summed; while the sum exceeds the
/// budget plus this cycle's dissipation, the increase of the lowest-priority
/// subsystem still requesting one is cut back, down to its previous
/// stiffness (fig. 3.8), then the next higher one's. Decreases are always
/// admitted and credit the budget.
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
      : springs_(kinds, K0), budget_max_(std::isfinite(budget_max) && budget_max > 0.0 ? budget_max : 0.0) {}

  /// One control cycle: candidate stiffnesses `K_candidate` (from the
  /// scaling of secs. 3.4.1-3.4.2), current displacements `x` (dp in m or
  /// eps, per subsystem) and the energy `dissipated` by the dampers over the
  /// last period (J, >= 0). Afterwards stiffness(s) is what to apply.
  PassivityCheckStep<S> step(const std::array<Eigen::Matrix3d, S>& K_candidate,
                             const std::array<Eigen::Vector3d, S>& x, double dissipated) noexcept {
    PassivityCheckStep<S> out = springs_.requests(K_candidate, x);
    out.dissipated = credited_dissipation(dissipated, out.flags);
    const double available = budget_ + out.dissipated;
    detail::ShapedStiffnesses<S>::admit(out, available);
    springs_.commit(out, K_candidate);
    const double left = available - out.injected;
    budget_ = left < 0.0 ? 0.0 : (left > budget_max_ ? budget_max_ : left);
    out.budget = budget_;
    return out;
  }

  /// The stiffness subsystem `s` applies (the admitted one), previous-cycle
  /// value K^pre' for the next step.
  [[nodiscard]] const Eigen::Matrix3d& stiffness(std::size_t s) const noexcept { return springs_.stiffness(s); }
  /// The stored budget (J).
  [[nodiscard]] double budget() const noexcept { return budget_; }

 private:
  detail::ShapedStiffnesses<S> springs_;
  double budget_ = 0.0;
  double budget_max_;
};

}  // namespace bondc::control
