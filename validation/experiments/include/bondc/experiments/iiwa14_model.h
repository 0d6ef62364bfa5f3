#pragma once
/// @file
/// The generated iiwa 14 kinematics and dynamics as the robot traits the
/// experiments' controllers use: the flange frame (iiwa_link_ee, generated
/// Jacobians) and the elbow point.
///
/// The generated header declares Jacobians for iiwa_link_ee only. The elbow
/// point (the origin of iiwa_link_4, on joint 4's axis) has its pose from
/// link_poses(); its translational Jacobian is taken by central differences
/// of link_poses() (h = 1e-6 rad: truncation about 1e-13 m/rad, rounding
/// about 1e-10 m/rad), 14 forward kinematics, no allocation. A generated
/// elbow frame would replace it.

#include <array>

#include <Eigen/Core>

#include "robots/iiwa14.h"

namespace bondc::experiments {

/// Traits of the generated iiwa 14.
struct Iiwa14Model {
  static constexpr int kDof = robots::iiwa14::kDof;
  using Vector = robots::iiwa14::Vector;
  using Matrix = robots::iiwa14::Matrix;
  using Jacobian = robots::iiwa14::Jacobian;
  using PointJacobian = Eigen::Matrix<double, 3, kDof>;
  /// Index of the elbow link (iiwa_link_4) in link_poses().
  static constexpr int kElbowLink = 4;
  /// URDF name of the elbow link and of the flange link.
  static constexpr const char* kElbowLinkName = "iiwa_link_4";
  static constexpr const char* kFlangeLinkName = "iiwa_link_ee";

  static spatial::SE3 flange_pose(const Vector& q) noexcept {
    return robots::iiwa14::pose_iiwa_link_ee(q);
  }
  static Jacobian flange_jacobian(const Vector& q) noexcept {
    return robots::iiwa14::hybrid_jacobian_iiwa_link_ee(q);
  }
  static Eigen::Vector3d elbow_point(const Vector& q) noexcept {
    return robots::iiwa14::link_poses(q)[kElbowLink].p;
  }
  static PointJacobian elbow_jacobian(const Vector& q) noexcept {
    constexpr double h = 1e-6;
    PointJacobian J;
    for (int i = 0; i < kDof; ++i) {
      Vector qp = q;
      Vector qm = q;
      qp[i] += h;
      qm[i] -= h;
      J.col(i) = (elbow_point(qp) - elbow_point(qm)) / (2.0 * h);
    }
    return J;
  }
  static Matrix mass(const Vector& q) noexcept { return robots::iiwa14::mass_matrix(q); }
  static Vector gravity(const Vector& q) noexcept { return robots::iiwa14::gravity_torques(q); }
  static Vector coriolis_transpose(const Vector& q, const Vector& qd) noexcept {
    return robots::iiwa14::kinetic_energy_gradient(q, qd);
  }
};

/// Reflected rotor inertias the experiments give the simulated iiwa, kg m^2.
/// The URDF has no drive data and KUKA publishes none; these are the values
/// Franka publishes for its FR3 (a torque-controlled 7-joint arm of the same
/// class, listed in Drake's franka_description README), an assumption of
/// the right order. Without rotors the URDF's wrist is so light (joint 7:
/// about 1e-3 kg m^2) that the tables' joint damping beta_ns = 1.2 N m s/rad
/// held over 5 ms is unstable (beta T / I > 2).
inline constexpr std::array<double, 7> kAssumedReflectedInertia = {0.606, 0.606, 0.462, 0.462,
                                                                   0.206, 0.206, 0.206};

/// The iiwa 14 with those rotors: M(q) + diag(kAssumedReflectedInertia) (the
/// rotors' transverse inertia, 1e-4 of it at gear ratio 100, neglected).
/// What the robot's own model is for the collision observer.
struct Iiwa14RotorModel : Iiwa14Model {
  static Matrix mass(const Vector& q) noexcept {
    Matrix M = Iiwa14Model::mass(q);
    for (int i = 0; i < kDof; ++i) {
      M(i, i) += kAssumedReflectedInertia[static_cast<std::size_t>(i)];
    }
    return M;
  }
};

}  // namespace bondc::experiments
