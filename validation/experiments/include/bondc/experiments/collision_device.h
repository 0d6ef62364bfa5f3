#pragma once
/// @file
/// The collision measurement device of the dissertation's sec. 4.2.1 and
/// appendix G.1 as an external force element of the Simbody plant: a spring
/// (25 N/mm for the arm, 75 N/mm for the hand) in series with a 10 mm
/// elastomer pad, on a rigid pillar.
///
/// Geometry: the pad's free surface is a plane through `surface_point` with
/// unit normal `normal` pointing into the device (the direction in which the
/// robot compresses it). One contact point, fixed on a chosen link,
/// interacts with it: its penetration is delta = normal . (c - surface_point),
/// and for delta > 0 the device pushes the link back with the force
/// -F(delta) normal at c. Frictionless, and the plane is unbounded (the real
/// device has a finite face and a guided spring of finite travel).
///
/// The pad: the dissertation gives only its thickness (0.01 m) and material
/// (NK-SH40, a foam rubber "resembling skin"), no force law. We use a
/// stiffening law with zero stiffness at first touch that bottoms out at the
/// pad's thickness h:
///   F_pad(d) = k_pad d^2 / (h - d),  0 <= d < h,
/// stiffness k_pad d (2h - d) / (h - d)^2 (0 at d = 0, k_pad at
/// d = h (1 - 1/sqrt 2), unbounded as d -> h). k_pad is our assumption
/// (default 20 N/mm, i.e. 24 N at 2.9 mm, 90 N at 5 mm); the spring sets the
/// device's stiffness once the pad is compressed.
///
/// In series both carry the same force, so the compliances add:
///   delta(F) = F / k_spring + d_pad(F),
///   d_pad(F) = (sqrt(F^2 + 4 k_pad h F) - F) / (2 k_pad),
/// and F(delta) is the root of a quadratic in the pad compression d,
///   (k_pad - k_spring) d^2 + k_spring (delta + h) d - k_spring delta h = 0,
/// taken in the numerically stable form. Stored energy (the device is
/// elastic, hence conservative):
///   E = F^2 / (2 k_spring) + k_pad (-h d - d^2/2 - h^2 ln(1 - d/h)).
///
/// Regularisation: F(delta) is C^1 in delta (F ~ k_pad delta^2 / h at first
/// touch, so the force and its slope are continuous at contact); the second
/// derivative jumps once, at contact, which the error-controlled integrator
/// handles by shortening its step there. No damping: the pad's hysteresis
/// is not given either, and an elastic device keeps the energy accounting
/// exact (it is the potential E above).

#include <functional>
#include <string>

#include <Eigen/Core>

#include "bondc/spatial/se3.h"
#include "bondc/validation/simbody_plant.h"

namespace bondc::experiments {

/// Parameters of the device (SI units).
struct CollisionDeviceParams {
  /// Spring stiffness, N/m: 25e3 (arm) or 75e3 (hand).
  double spring_stiffness = 25e3;
  /// Pad thickness h, m.
  double pad_thickness = 0.01;
  /// Pad stiffness parameter k_pad of F_pad = k_pad d^2 / (h - d), N/m.
  double pad_stiffness = 20e3;
  /// A point of the pad's free surface, world frame, m.
  Eigen::Vector3d surface_point = Eigen::Vector3d::Zero();
  /// Unit normal pointing into the device (direction of compression).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();

  /// The arm spring of sec. 4.2.1 (25 N/mm).
  static constexpr double kArmSpring = 25e3;
  /// The hand spring of sec. 4.2.1 (75 N/mm).
  static constexpr double kHandSpring = 75e3;
};

/// The device's state for a given robot configuration.
struct DeviceReading {
  /// Penetration delta of the contact point past the pad surface, m (<= 0:
  /// no contact).
  double penetration = 0.0;
  /// Spring compression, m.
  double spring_compression = 0.0;
  /// Pad compression, m.
  double pad_compression = 0.0;
  /// Contact force magnitude, N (what the device's force sensor reads).
  double force = 0.0;
  /// Elastic energy stored in the device, J.
  double energy = 0.0;
  /// World position of the contact point, m.
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();
};

/// The device as an external force element. `world_H_link(q)` gives the
/// pose of `link` (e.g. from the generated link_poses()); the contact point
/// is `link_p_contact` in the link frame.
class CollisionDevice final : public validation::ExternalForceElement {
 public:
  /// Kinematics of the contacting link.
  using LinkPose = std::function<spatial::SE3(const Eigen::VectorXd& q)>;

  CollisionDevice(const CollisionDeviceParams& params, std::string link,
                  const Eigen::Vector3d& link_p_contact, LinkPose world_H_link);

  /// Pad force for pad compression d (m), N; +inf at d >= h.
  [[nodiscard]] double pad_force(double d) const noexcept;
  /// Pad compression carrying force F (N), m: the inverse of pad_force().
  [[nodiscard]] double pad_compression(double force) const noexcept;
  /// Pad compression for a total penetration delta (m) of spring and pad
  /// in series, m.
  [[nodiscard]] double series_pad_compression(double delta) const noexcept;
  /// Device force for a penetration delta (m), N (0 for delta <= 0).
  [[nodiscard]] double force(double delta) const noexcept;
  /// Elastic energy stored at penetration delta (m), J.
  [[nodiscard]] double energy(double delta) const noexcept;
  /// The device's state at configuration q.
  [[nodiscard]] DeviceReading read(const Eigen::VectorXd& q) const;

  /// ExternalForceElement: the contact force on the link.
  void apply(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
             validation::ExternalLoads& loads) const override;

  /// The parameters.
  [[nodiscard]] const CollisionDeviceParams& params() const noexcept { return params_; }
  /// The contacting link.
  [[nodiscard]] const std::string& link() const noexcept { return link_; }

 private:
  CollisionDeviceParams params_;
  std::string link_;
  Eigen::Vector3d link_p_contact_;
  LinkPose world_H_link_;
};

}  // namespace bondc::experiments
