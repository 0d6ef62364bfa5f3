#pragma once
/// @file
/// A read-only kinematic and inertial model of a fixed-base serial or tree
/// robot, loaded from URDF (see urdf_loader.h). Following Pinocchio, the model
/// holds constants only; algorithms that need scratch memory keep it elsewhere.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/spatial/se3.h"

namespace bondc::robot {

/// The kinds of moving joint bondc supports. URDF `continuous` joints become
/// revolute joints without position limits; `fixed` joints are merged away.
enum class JointType { kRevolute, kPrismatic };

/// Rigid-body inertia of one body, expressed in the body frame.
struct Inertia {
  /// Mass, kg.
  double mass = 0.0;
  /// Centre of mass in the body frame, m.
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// Rotational inertia about the centre of mass, axes of the body frame, kg m^2.
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();

  /// Adds `other`, given in this body's frame, by the parallel-axis theorem
  /// (masses add, centres of mass average, both inertias are shifted to the
  /// common centre of mass before summing).
  void add(const Inertia& other) noexcept;
  /// This inertia re-expressed in frame a, given a_H_b where b is the frame it
  /// is expressed in now.
  [[nodiscard]] Inertia transformed(const spatial::SE3& a_H_b) const noexcept;
  /// The eigenvalues of inertia_com (the principal moments), ascending, kg m^2.
  [[nodiscard]] Eigen::Vector3d principal_moments() const;
  /// Why this is no rigid body's inertia, or empty: the mass must be finite
  /// and >= 0, the principal moments finite, >= 0 and obey the triangle
  /// inequality I1 + I2 >= I3 (mass densities are non-negative). Massless
  /// bodies (mass 0, inertia 0) are valid.
  [[nodiscard]] std::string physical_problem() const;
  /// True when mass > 0 and every principal moment > 1e-9 of the largest
  /// (all finite; the margin covers the rounding of the eigenvalues): the
  /// body's spatial inertia is then positive definite, and a tree of such
  /// bodies on non-zero joint axes has a positive definite M(q).
  [[nodiscard]] bool positive_definite() const;
};

/// One moving joint and the body it moves. Joint i moves body i; bodies are in
/// topological order, so parent < i.
///
/// The body frame of body i is the URDF frame of the link the joint moves (the
/// joint frame). Its pose relative to the parent body frame is
/// parent_H_i(q) = placement * J(q), with J(q) a rotation by q (rad) about
/// `axis` for revolute joints, or a translation by q (m) along `axis` for
/// prismatic ones; `axis` is a unit vector in the body frame.
struct Joint {
  /// URDF joint name.
  std::string name;
  /// URDF name of the link this joint moves (its body).
  std::string link;
  /// Revolute (q in rad) or prismatic (q in m).
  JointType type = JointType::kRevolute;
  /// Index of the parent body, or -1 for the fixed base.
  int parent = -1;
  /// parent_H_i at q = 0 (includes the placements of merged fixed joints).
  spatial::SE3 placement;
  /// Unit joint axis in the body frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Whether lower/upper are meaningful (false for URDF continuous joints).
  bool has_position_limits = false;
  /// Lower position limit, rad or m.
  double lower = 0.0;
  /// Upper position limit, rad or m.
  double upper = 0.0;
  /// Velocity limit (rad/s or m/s), 0 if the URDF gives none.
  double velocity_limit = 0.0;
  /// Effort limit (N m or N), 0 if the URDF gives none.
  double effort_limit = 0.0;
  /// Viscous damping coefficient (N m s/rad or N s/m) from <dynamics>.
  double damping = 0.0;
  /// Coulomb friction from <dynamics> (kept for reference; not modelled).
  double friction = 0.0;
  /// Inertia of the body, including links merged into it by fixed joints.
  Inertia inertia;
};

/// A named frame rigidly attached to a body (or to the base).
struct Frame {
  /// Frame name: a URDF link name, or a user-declared name.
  std::string name;
  /// Index of the body the frame is fixed to, -1 for the base.
  int body = -1;
  /// body_H_frame, constant.
  spatial::SE3 placement;
  /// True for the frame of a URDF link, false for a frame added by add_frame().
  bool is_link = true;
  /// The link frame it is fixed to (itself for a link; for a frame added at
  /// another added frame, that frame's link) and link_H_frame, constant.
  std::string link;
  spatial::SE3 link_H_frame;
};

/// A fixed-base robot: n one-degree-of-freedom joints and named frames.
/// The world frame is the frame of the URDF root link (the base).
class RobotModel {
 public:
  /// Robot name from the URDF <robot name=...>.
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// URDF root link name (the base, fixed to the world).
  [[nodiscard]] const std::string& base_link() const noexcept { return base_link_; }
  /// Path of the URDF file it was loaded from (for messages).
  [[nodiscard]] const std::string& source() const noexcept { return source_; }
  /// Number of joints, which is the number of moving bodies and of coordinates.
  [[nodiscard]] int dof() const noexcept { return static_cast<int>(joints_.size()); }
  /// Moving joints in topological order.
  [[nodiscard]] const std::vector<Joint>& joints() const noexcept { return joints_; }
  /// Frames: one per URDF link (in URDF tree order), then declared frames.
  [[nodiscard]] const std::vector<Frame>& frames() const noexcept { return frames_; }
  /// The frame named `name`, or nullptr.
  [[nodiscard]] const Frame* find_frame(const std::string& name) const noexcept;
  /// Index of the joint named `name`, or -1.
  [[nodiscard]] int find_joint(const std::string& name) const noexcept;

  /// world_H_frame of `frame` at the joint coordinates `q` (dof() entries):
  /// the product of the joint placements and motions along the chain
  /// (the generated kinematics evaluate the same at run time).
  [[nodiscard]] spatial::SE3 frame_pose(const Frame& frame, const std::vector<double>& q) const;

  /// Declares a frame `name` fixed to the frame (or link) `attached_to` with
  /// the constant offset attached_H_frame. Returns an empty string on success,
  /// otherwise the error message (unknown frame, duplicate name).
  [[nodiscard]] std::string add_frame(const std::string& name, const std::string& attached_to,
                                      const spatial::SE3& attached_H_frame = {});

 private:
  friend class UrdfLoader;
  std::string name_;
  std::string base_link_;
  std::string source_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
};

}  // namespace bondc::robot
