#pragma once
/// @file
/// Status flags shared by the controller kernels.
///
/// Every kernel returns its result together with a Flags word. A flag never
/// means that the output is undefined: each kernel documents the safe output
/// it gives when the flag is set (typically zero torque or wrench, the
/// previous stiffness, or a clamped value), so that a controller can always
/// apply what it gets and report the flag in its telemetry.

#include <cmath>
#include <cstdint>

namespace bondc::control {

/// Bit set of kernel conditions. Combine with |, test with has().
enum class Flag : std::uint32_t {
  kNone = 0,
  /// An input held NaN or Inf; the kernel returned its documented safe output.
  kNonFiniteInput = 1u << 0,
  /// A matrix to be inverted was singular or below the rank threshold in some
  /// direction; that direction was truncated (pseudo-inverse) or clamped.
  kSingular = 1u << 1,
  /// A value was clamped to a documented threshold (an inertia singular
  /// value, a negative eigenvalue of a matrix that must be semi-definite, a
  /// scaling factor).
  kClamped = 1u << 2,
  /// A matrix that must be positive semi-definite (a damping designed by
  /// eq. 3.34) had negative eigenvalues; they were set to zero.
  kIndefinite = 1u << 10,
  /// A constrained task mass or inertia is unbounded along a direction
  /// (no consistent motion there); its stiffness was removed.
  kUnbounded = 1u << 3,
  /// A stiffness scaling reduced at least one direction (a task conflict).
  kConflict = 1u << 4,
  /// A stiffness increase was suspended (the previous stiffness was kept)
  /// because the available energy did not cover it.
  kSuspended = 1u << 5,
  /// An energy tank or budget is at its lower limit or ramping towards it.
  kTankLow = 1u << 6,
  /// An energy tank is at its upper limit; energy offered to it was dissipated.
  kTankFull = 1u << 7,
  /// The energy budget L_max of chapter 4 is exceeded (kappa < 1).
  kBudgetExceeded = 1u << 8,
  /// The kinetic energy alone exceeds the budget (kappa = 0, joint potential
  /// of eq. 4.12 active).
  kKineticOverBudget = 1u << 9,
  /// A controller's command exceeded a joint's torque limit (the URDF's
  /// effort limit, or the robot's torque_limit / torque_rate_limit): it was
  /// clamped to the limit where the model asks for clamping, else only
  /// flagged.
  kTorqueLimit = 1u << 11,
};

/// A combination of Flag bits.
class Flags {
 public:
  constexpr Flags() noexcept = default;
  constexpr Flags(Flag f) noexcept : bits_(static_cast<std::uint32_t>(f)) {}  // NOLINT: implicit by design

  /// True when every bit of `f` is set.
  [[nodiscard]] constexpr bool has(Flag f) const noexcept {
    const auto b = static_cast<std::uint32_t>(f);
    return (bits_ & b) == b && b != 0u;
  }
  /// True when no flag is set.
  [[nodiscard]] constexpr bool none() const noexcept { return bits_ == 0u; }
  /// The raw bits (for telemetry).
  [[nodiscard]] constexpr std::uint32_t bits() const noexcept { return bits_; }
  /// The flags a generated controller's Telemetry::flags holds (bits() as a
  /// double).
  [[nodiscard]] static constexpr Flags from_telemetry(double telemetry_flags) noexcept {
    Flags f;
    f.bits_ = static_cast<std::uint32_t>(telemetry_flags);
    return f;
  }

  constexpr Flags& operator|=(Flags other) noexcept {
    bits_ |= other.bits_;
    return *this;
  }
  friend constexpr Flags operator|(Flags a, Flags b) noexcept { return a |= b; }
  friend constexpr bool operator==(Flags a, Flags b) noexcept { return a.bits_ == b.bits_; }

 private:
  std::uint32_t bits_ = 0u;
};

/// Flag | Flag gives Flags (the enumerators are not Flags themselves).
[[nodiscard]] constexpr Flags operator|(Flag a, Flag b) noexcept { return Flags(a) | Flags(b); }

/// A dissipated energy (J) as a guard credits it: NaN/Inf as 0, flagged
/// kNonFiniteInput; a negative one (rounding in the caller's quadrature) as
/// 0, flagged kClamped. A guard never pays from energy nobody dissipated.
[[nodiscard]] inline double credited_dissipation(double dissipated, Flags& flags) noexcept {
  if (!std::isfinite(dissipated)) {
    flags |= Flag::kNonFiniteInput;
    return 0.0;
  }
  if (dissipated < 0.0) {
    flags |= Flag::kClamped;
    return 0.0;
  }
  return dissipated;
}

}  // namespace bondc::control
