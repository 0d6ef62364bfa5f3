#pragma once
/// @file
/// Shaped stiffnesses whose increases an energy tank pays (Duindam and
/// Stramigioli): the tank-wrapped impedance-shaping controller, the sampled
/// counterpart of the check of sec. 3.4.6 with a tank in place of the
/// per-period budget.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "bondc/control/energy_tank.h"
#include "bondc/control/flags.h"
#include "bondc/control/hierarchical_passivity_check.h"

namespace bondc::control {

/// S shaped subsystems (index 0 the highest priority) paid from one tank.
///
/// Each cycle the dampers' dissipation `dissipated` flows into the tank;
/// the candidates' requests c x^T (K_cand - K^pre) x are admitted as in
/// fig. 3.8 (the lowest-priority increase held back first) while their sum
/// stays within the tank's energy above T_min, and the tank pays their sum
/// (decreases refill it, up to T_max). So the energy the shaping injects over
/// any run is at most T(0) - T_min plus the dissipated energy.
template <std::size_t S>
class TankGuardedStiffness {
 public:
  /// Subsystems of `kinds` starting at stiffnesses `K0`, paid from `tank`.
  TankGuardedStiffness(const std::array<SpringKind, S>& kinds, const std::array<Eigen::Matrix3d, S>& K0,
                       const EnergyTank& tank) noexcept
      : springs_(kinds, K0), tank_(tank) {}

  /// One control cycle (the arguments of HierarchicalPassivityCheck::step);
  /// the step's `budget` is the tank level afterwards.
  PassivityCheckStep<S> step(const std::array<Eigen::Matrix3d, S>& K_candidate,
                             const std::array<Eigen::Vector3d, S>& x, double dissipated) noexcept {
    PassivityCheckStep<S> out = springs_.requests(K_candidate, x);
    out.dissipated = credited_dissipation(dissipated, out.flags);
    // Admitted against what the tank holds above T_min less a rounding
    // margin: the admitted energy is a rounded sum of fractions times
    // requests, and try_pay() refuses, suspending every spring, a payment
    // that takes the tank one ulp below T_min (seen on random sequences).
    double scale = tank_.level() + std::abs(out.dissipated);
    for (std::size_t s = 0; s < S; ++s) {
      scale += std::abs(out.requested[s]);
    }
    const double margin = 16.0 * std::numeric_limits<double>::epsilon() * scale;
    detail::ShapedStiffnesses<S>::admit(out, tank_.level() - tank_.lower_limit() + out.dissipated - margin);
    const TankStep paid = tank_.try_pay(out.injected, out.dissipated);
    if (paid.fraction < 1.0) {
      // Rounding left the admitted sum a few ulps above what the tank holds:
      // nothing changes this cycle (the dissipation has flowed in).
      out.fraction.fill(0.0);
      out.injected = 0.0;
      out.flags |= Flag::kSuspended;
    }
    out.flags |= paid.flags;
    springs_.commit(out, K_candidate);
    out.budget = tank_.level();
    return out;
  }

  /// The stiffness subsystem `s` applies.
  [[nodiscard]] const Eigen::Matrix3d& stiffness(std::size_t s) const noexcept { return springs_.stiffness(s); }
  /// The tank.
  [[nodiscard]] const EnergyTank& tank() const noexcept { return tank_; }

 private:
  detail::ShapedStiffnesses<S> springs_;
  EnergyTank tank_;
};

}  // namespace bondc::control
