#include "bondc/robot/robot_model.h"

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
  frames_.push_back(Frame{name, parent->body, parent->placement * attached_H_frame, false});
  return {};
}

}  // namespace bondc::robot
