#pragma once
/// @file
/// An energy tank (Duindam and Stramigioli) as a reusable guard, in the
/// sampled form a controller runs once per period.

#include <cmath>

#include "bondc/control/flags.h"

namespace bondc::control {

/// Limits of a tank (J).
struct EnergyTankParams {
  /// T_min > 0: the tank never goes below it, so its state x_t = sqrt(2 T)
  /// never reaches 0 (the continuous form divides by x_t).
  double T_min = 0.01;
  /// T_max: above it the tank absorbs nothing; energy offered is dissipated.
  double T_max = 1.0;
  /// Width of the ramp above T_min over which demands are admitted only in
  /// part: the fraction falls linearly from 1 at T_min + ramp to 0 at T_min.
  /// The default (0: use T_min) is the ramp the generated continuous-time
  /// tanks use (from 2 T_min down to T_min, docs/design.md).
  double ramp = 0.0;
};

/// What one period of the tank did.
struct TankStep {
  /// Fraction of the demanded energy paid, in [0, 1]: scale the non-passive
  /// action (a modulation rate, a projected torque) by it this period.
  double fraction = 0.0;
  /// Energy paid out (J), fraction times the demand when the demand is
  /// positive; a negative demand (energy returned to the tank) is counted here
  /// with its sign.
  double paid = 0.0;
  /// Energy offered above T_max and dissipated (J, >= 0).
  double spilled = 0.0;
  /// Tank level after the period (J), in [T_min, T_max].
  double level = 0.0;
  /// kTankLow: the fraction is below 1 (ramp or floor). kTankFull: energy
  /// spilled. kNonFiniteInput: a NaN/Inf demand is refused (fraction 0), a
  /// NaN/Inf dissipation credited as 0. kClamped: a negative dissipation
  /// credited as 0.
  Flags flags;
};

/// An energy tank with level T in [T_min, T_max].
///
/// Power balance per period, with D >= 0 the energy the controller's dampers
/// dissipated (routed into the tank) and E the energy a non-passive action
/// demands: T+ = min(T + D - s E, T_max), s in [0, 1] chosen so that T+ >=
/// T_min. Hence the energy paid out over any run is at most T(0) - T_min plus
/// everything dissipated into the tank, whatever the demands: the guarded
/// controller together with the tank is passive.
class EnergyTank {
 public:
  /// A tank at `initial_level` (clamped into [T_min, T_max]). Invalid limits
  /// (not finite, T_min <= 0, T_max < T_min) give T_min = T_max = the
  /// defaults' T_min, a tank that pays nothing.
  explicit EnergyTank(double initial_level, const EnergyTankParams& params = {}) noexcept {
    const bool valid = std::isfinite(params.T_min) && std::isfinite(params.T_max) && params.T_min > 0.0 &&
                       params.T_max >= params.T_min && std::isfinite(params.ramp) && params.ramp >= 0.0;
    T_min_ = valid ? params.T_min : EnergyTankParams{}.T_min;
    T_max_ = valid ? params.T_max : T_min_;
    ramp_ = valid && params.ramp > 0.0 ? params.ramp : T_min_;
    level_ = std::isfinite(initial_level) ? clamp(initial_level) : T_min_;
  }

  /// One period with the fractional (ramped) admission: dissipation
  /// `dissipated` flows in, `demanded` is the energy the guarded action wants
  /// this period (negative: it returns energy).
  TankStep step(double demanded, double dissipated) noexcept {
    TankStep out;
    dissipated = credited_dissipation(dissipated, out.flags);
    const double available = level_ + dissipated;
    if (!std::isfinite(demanded)) {
      out.flags |= Flag::kNonFiniteInput;
      demanded = 0.0;
      out.fraction = 0.0;
    } else if (demanded <= 0.0) {
      out.fraction = 1.0;
    } else {
      double s = (available - T_min_) / ramp_;                     // the ramp
      const double floor = (available - T_min_) / demanded;        // never below T_min
      s = s < floor ? s : floor;
      s = s > 1.0 ? 1.0 : (s < 0.0 ? 0.0 : s);
      out.fraction = s;
      if (s < 1.0) {
        out.flags |= Flag::kTankLow;
      }
    }
    out.paid = out.fraction * demanded;
    settle(available - out.paid, out);
    return out;
  }

  /// All-or-nothing admission of a change that costs `delta_H` (J), the
  /// sampled form of the generated tanks (docs/design.md): a change that
  /// releases energy (delta_H <= 0) is always admitted, one that costs is
  /// admitted only if the level stays at or above T_min; otherwise the caller
  /// keeps its previous value. Dissipation `dissipated` flows in first.
  TankStep try_pay(double delta_H, double dissipated = 0.0) noexcept {
    TankStep out;
    dissipated = credited_dissipation(dissipated, out.flags);
    const double available = level_ + dissipated;
    if (!std::isfinite(delta_H)) {
      out.flags |= Flag::kNonFiniteInput;
    } else if (delta_H <= 0.0 || available - delta_H >= T_min_) {
      out.fraction = 1.0;
      out.paid = delta_H;
    } else {
      out.flags |= Flag::kTankLow;
    }
    settle(available - out.paid, out);
    return out;
  }

  /// Tank level T (J).
  [[nodiscard]] double level() const noexcept { return level_; }
  /// Tank state x_t = sqrt(2 T) (sqrt(J)).
  [[nodiscard]] double state() const noexcept { return std::sqrt(2.0 * level_); }
  /// Lower limit T_min (J).
  [[nodiscard]] double lower_limit() const noexcept { return T_min_; }
  /// Upper limit T_max (J).
  [[nodiscard]] double upper_limit() const noexcept { return T_max_; }

 private:
  [[nodiscard]] double clamp(double T) const noexcept { return T < T_min_ ? T_min_ : (T > T_max_ ? T_max_ : T); }

  void settle(double T, TankStep& out) noexcept {
    if (T > T_max_) {
      out.spilled = T - T_max_;
      out.flags |= Flag::kTankFull;
    }
    if (T < T_min_) {
      // Rounding in ((available - T_min) / demand) * demand can leave T a
      // few ulps below T_min: pay that much less, the floor is hard.
      out.paid -= T_min_ - T;
      T = T_min_;
    }
    level_ = clamp(T);
    out.level = level_;
  }

  double T_min_ = 0.0;
  double T_max_ = 0.0;
  double ramp_ = 0.0;
  double level_ = 0.0;
};

}  // namespace bondc::control
