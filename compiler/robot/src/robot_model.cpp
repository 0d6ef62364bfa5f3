#include "bondc/robot/robot_model.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "bondc/spatial/skew.h"

namespace bondc::robot {

void Inertia::add(const Inertia& other) noexcept {
  const double m = mass + other.mass;
  if (m <= 0.0) {
    return;
  }
  const Eigen::Vector3d c = (mass * com + other.mass * other.com) / m;
  // Parallel-axis theorem: I_c = I_com + m (|d|^2 1 - d d^T), d = com - c.
  const auto shifted = [&c](const Inertia& in) {
    const Eigen::Vector3d d = in.com - c;
    return Eigen::Matrix3d(in.inertia_com +
                           in.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() -
                                      d * d.transpose()));
  };
  inertia_com = shifted(*this) + shifted(other);
  com = c;
  mass = m;
}

Inertia Inertia::transformed(const spatial::SE3& a_H_b) const noexcept {
  Inertia out;
  out.mass = mass;
  out.com = a_H_b.act(com);
  out.inertia_com = a_H_b.R * inertia_com * a_H_b.R.transpose();
  return out;
}

Eigen::Vector3d Inertia::principal_moments() const {
  if (!inertia_com.allFinite()) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia_com, Eigen::EigenvaluesOnly).eigenvalues();
}

std::string Inertia::physical_problem() const {
  const auto number = [](double v) {
    std::ostringstream s;
    s << std::setprecision(6) << v;
    return s.str();
  };
  if (!std::isfinite(mass) || mass < 0.0) return "mass " + number(mass) + " kg; a mass must be finite and >= 0";
  const Eigen::Vector3d I = principal_moments();
  if (!I.allFinite()) return "an inertia that is not finite";
  const std::string moments = number(I[0]) + ", " + number(I[1]) + " and " + number(I[2]) + " kg m^2";
  // URDF files print inertias with a few significant digits: a rod or a
  // lamina (I1 = 0 or I1 + I2 = I3) misses the bound by the rounding of the
  // printed values, which this tolerance (relative to the largest moment)
  // accepts.
  const double tolerance = 1e-6 * std::abs(I[2]);
  if (I[0] < -tolerance)
    return "an inertia that is not positive semi-definite: its principal moments are " + moments;
  if (I[0] + I[1] < I[2] - tolerance)
    return "principal moments of inertia " + moments + ", which violate the triangle inequality I1 + I2 >= I3 " +
           "of a rigid body";
  return {};
}

bool Inertia::positive_definite() const {
  // The computed eigenvalues of a singular tensor (a rod) are off by about
  // eps * I3 and may come out positive: the margin keeps them from counting.
  const Eigen::Vector3d I = principal_moments();
  return std::isfinite(mass) && mass > 0.0 && I[0] > 1e-9 * I[2];
}

const Frame* RobotModel::find_frame(const std::string& name) const noexcept {
  for (const Frame& f : frames_) {
    if (f.name == name) {
      return &f;
    }
  }
  return nullptr;
}

int RobotModel::find_joint(const std::string& name) const noexcept {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

spatial::SE3 RobotModel::frame_pose(const Frame& frame, const std::vector<double>& q) const {
  // Bodies are in topological order (parent < i): one pass gives world_H_i.
  std::vector<spatial::SE3> world_H_body(joints_.size());
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    const double qi = i < q.size() ? q[i] : 0.0;
    spatial::SE3 motion;  // J(q_i)
    if (j.type == JointType::kRevolute)
      motion.R = Eigen::AngleAxisd(qi, j.axis).toRotationMatrix();
    else
      motion.p = qi * j.axis;
    const spatial::SE3 parent = j.parent < 0 ? spatial::SE3{} : world_H_body[static_cast<std::size_t>(j.parent)];
    world_H_body[i] = parent * j.placement * motion;
  }
  const spatial::SE3 body = frame.body < 0 ? spatial::SE3{} : world_H_body[static_cast<std::size_t>(frame.body)];
  return body * frame.placement;
}

std::string RobotModel::add_frame(const std::string& name, const std::string& attached_to,
                                  const spatial::SE3& attached_H_frame) {
  const std::string where = source_.empty() ? std::string("robot '" + name_ + "'") : source_;
  if (find_frame(name) != nullptr) {
    return where + ": error: frame '" + name + "' is already defined";
  }
  const Frame* parent = find_frame(attached_to);
  if (parent == nullptr) {
    return where + ": error: unknown link or frame '" + attached_to + "' in robot '" + name_ +
           "'";
  }
  frames_.push_back(Frame{name, parent->body, parent->placement * attached_H_frame, false, parent->link,
                          parent->link_H_frame * attached_H_frame});
  return {};
}

}  // namespace bondc::robot
