#pragma once
/// @file
/// The end-effector line of experiment 1 (dissertation sec. 3.5.1).

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "bondc/control/trajectory_reference.h"

namespace bondc::control {

/// Back and forth along a line: each stroke covers `stroke` metres along the
/// unit `direction` in `stroke_time` seconds with the cosine profile of the
/// dissertation's table G.2, s(t) = stroke/2 (1 - cos(pi t / stroke_time)),
/// so one back-and-forth cycle takes 2 stroke_time and velocity is zero at
/// every turning point; `cycles` cycles, then the start pose is held. The
/// orientation is held at `R0` throughout. Sec. 3.5.1 gives the stroke
/// (A = 0.15 m), the time (3 s) and three cycles, not the profile; the
/// profile is table G.2's.
///
/// Pose and velocity are continuous for all t (the profile starts and ends
/// at rest); the acceleration jumps from 0 to stroke/2 (pi/stroke_time)^2 at
/// t = 0 (and back at the end) and is continuous in between.
/// noexcept, no allocation.
class LineTrajectory {
 public:
  /// Starts at `p0` with orientation `R0`.
  LineTrajectory(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                 const Eigen::Vector3d& direction, double stroke, double stroke_time,
                 int cycles) noexcept
      : p0_(p0), R0_(R0), u_(direction.normalized()), stroke_(stroke),
        stroke_time_(stroke_time), cycles_(cycles) {}

  /// The experiment's line: A = 0.15 m per stroke of 3 s, three cycles.
  static LineTrajectory experiment1(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                                    const Eigen::Vector3d& direction = Eigen::Vector3d::UnitX()) noexcept {
    return LineTrajectory(p0, R0, direction, 0.15, 3.0, 3);
  }

  /// Total duration of the motion, s.
  [[nodiscard]] double duration() const noexcept {
    return 2.0 * stroke_time_ * static_cast<double>(cycles_);
  }

  /// Desired pose and twist at time `t` (s); before 0 and after duration()
  /// the start pose at rest.
  [[nodiscard]] CartesianReference at(double t) const noexcept {
    CartesianReference ref;
    ref.R = R0_;
    ref.p = p0_;
    if (!(t > 0.0) || t >= duration()) {
      return ref;
    }
    const double w = std::numbers::pi / stroke_time_;
    const double half = 0.5 * stroke_;
    ref.p = p0_ + half * (1.0 - std::cos(w * t)) * u_;
    ref.v = half * w * std::sin(w * t) * u_;
    ref.a = half * w * w * std::cos(w * t) * u_;
    return ref;
  }

 private:
  Eigen::Vector3d p0_;
  Eigen::Matrix3d R0_;
  Eigen::Vector3d u_;
  double stroke_;
  double stroke_time_;
  int cycles_;
};

}  // namespace bondc::control
