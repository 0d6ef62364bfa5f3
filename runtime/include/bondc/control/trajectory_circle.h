#pragma once
/// @file
/// The end-effector circle of experiment 2 (dissertation sec. 3.5.2).

#include <cmath>
#include <numbers>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bondc/control/trajectory_reference.h"

namespace bondc::control {

/// A circle of diameter `diameter` through the start point `p0`, in the
/// plane with unit normal `normal`, its centre at p0 + diameter/2 * `toward`
/// (`toward` is made orthogonal to the normal), run `turns` times at
/// constant angular rate, one turn per `period` seconds, counter-clockwise
/// about the normal; then the start pose is held. The orientation is held at
/// `R0`. Sec. 3.5.2 gives D = 0.07 m, 5 s per turn and four turns, not the
/// plane nor the speed profile: we use constant speed, as "a circle in 5 s"
/// reads, and the horizontal plane by default.
///
/// The position is continuous for all t; the velocity jumps from 0 to
/// pi D / period at t = 0 and back at the end (constant speed from rest),
/// and is continuous in between. noexcept, no allocation.
class CircleTrajectory {
 public:
  /// Starts at `p0` with orientation `R0`.
  CircleTrajectory(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                   const Eigen::Vector3d& normal, const Eigen::Vector3d& toward, double diameter,
                   double period, int turns) noexcept
      : p0_(p0), R0_(R0), n_(normal.normalized()), radius_(0.5 * diameter), period_(period),
        turns_(turns) {
    // e1 points from the centre to the start, e2 = n x e1 is the direction
    // of motion at the start.
    const Eigen::Vector3d t = toward - toward.dot(n_) * n_;
    e1_ = -t.normalized();
    e2_ = n_.cross(e1_);
    centre_ = p0_ - radius_ * e1_;
  }

  /// The experiment's circle: D = 0.07 m, 5 s per turn, four turns, in the
  /// horizontal plane, its centre along -x of the start.
  static CircleTrajectory experiment2(const Eigen::Vector3d& p0, const Eigen::Matrix3d& R0,
                                      const Eigen::Vector3d& normal = Eigen::Vector3d::UnitZ(),
                                      const Eigen::Vector3d& toward = -Eigen::Vector3d::UnitX()) noexcept {
    return CircleTrajectory(p0, R0, normal, toward, 0.07, 5.0, 4);
  }

  /// Total duration of the motion, s.
  [[nodiscard]] double duration() const noexcept { return period_ * static_cast<double>(turns_); }

  /// Centre of the circle, m.
  [[nodiscard]] const Eigen::Vector3d& centre() const noexcept { return centre_; }

  /// Desired pose and twist at time `t` (s); before 0 and after duration()
  /// the start pose at rest.
  [[nodiscard]] CartesianReference at(double t) const noexcept {
    CartesianReference ref;
    ref.R = R0_;
    ref.p = p0_;
    if (!(t > 0.0) || t >= duration()) {
      return ref;
    }
    const double w = 2.0 * std::numbers::pi / period_;
    const double c = std::cos(w * t);
    const double s = std::sin(w * t);
    ref.p = centre_ + radius_ * (c * e1_ + s * e2_);
    ref.v = radius_ * w * (-s * e1_ + c * e2_);
    ref.a = -radius_ * w * w * (c * e1_ + s * e2_);
    return ref;
  }

 private:
  Eigen::Vector3d p0_;
  Eigen::Matrix3d R0_;
  Eigen::Vector3d n_;
  double radius_;
  double period_;
  int turns_;
  Eigen::Vector3d e1_ = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2_ = Eigen::Vector3d::UnitY();
  Eigen::Vector3d centre_ = Eigen::Vector3d::Zero();
};

}  // namespace bondc::control
