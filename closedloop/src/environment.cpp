#include "bondc/closedloop/environment.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "bondc/experiments/collision_device.h"

namespace bondc::closedloop {

namespace {

using validation::ExternalLoads;
using validation::FrameSpec;
using validation::SimbodyPlant;

/// A point fixed on a link: its world position, velocity and the link's
/// rotation, from the kinematics plant.
struct PointState {
  Eigen::Vector3d p, v, w;
  Eigen::Matrix3d R;
};

class LinkPoint {
 public:
  LinkPoint(std::shared_ptr<const SimbodyPlant> plant, const std::string& link, const Eigen::Vector3d& point)
      : plant_(std::move(plant)), frame_{link, spatial::SE3{Eigen::Matrix3d::Identity(), point}}, point_(point) {}
  PointState at(const Eigen::VectorXd& q, const Eigen::VectorXd* qd) const {
    spatial::SE3 pose;
    PointState s{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
    if (!plant_->frame_pose(q, frame_, pose)) return s;
    s.p = pose.p;
    s.R = pose.R;
    if (qd != nullptr) {
      Eigen::MatrixXd J;
      if (plant_->hybrid_jacobian(q, frame_, J)) {
        const Eigen::VectorXd twist = J * *qd;  // rows (v, w)
        s.v = twist.head<3>();
        s.w = twist.tail<3>();
      }
    }
    return s;
  }
  const std::string& link() const { return frame_.link; }
  // The moment about the link origin of a force f at the point.
  Eigen::Vector3d moment_of(const PointState& s, const Eigen::Vector3d& f) const { return (s.R * point_).cross(f); }

 private:
  std::shared_ptr<const SimbodyPlant> plant_;
  FrameSpec frame_;
  Eigen::Vector3d point_;
};

class WrenchElement final : public EnvironmentElement {
 public:
  WrenchElement(const WrenchLoad& load, std::shared_ptr<const SimbodyPlant> plant)
      : load_(load), at_(std::move(plant), load.link.value, load.point) {}
  void apply(double t, const Eigen::VectorXd& q, const Eigen::VectorXd&, ExternalLoads& loads) const override {
    const double s = wrench_envelope(load_, t);
    if (s == 0.0) return;
    const PointState p = at_.at(q, nullptr);
    const Eigen::Vector3d f = s * load_.force;
    loads.link_wrenches.push_back({at_.link(), spatial::Wrench{f, s * load_.moment + at_.moment_of(p, f)}});
  }
  EnvironmentReading read(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const override {
    const double s = wrench_envelope(load_, t);
    if (s == 0.0) return {};
    const PointState p = at_.at(q, &qd);
    return {0.0, s * (load_.force.dot(p.v) + load_.moment.dot(p.w)), 0.0};
  }

 private:
  WrenchLoad load_;
  LinkPoint at_;
};

class PlaneElement final : public EnvironmentElement {
 public:
  PlaneElement(const PlaneContact& c, std::shared_ptr<const SimbodyPlant> plant)
      : c_(c), at_(std::move(plant), c.link.value, c.point) {}
  // Penetration d (> 0 inside the obstacle) and the normal force.
  std::pair<double, double> contact(const PointState& p) const {
    const double d = -c_.normal.dot(p.p - c_.origin);
    if (d <= 0.0) return {d, 0.0};
    return {d, std::max(0.0, c_.stiffness * d - c_.damping * c_.normal.dot(p.v))};
  }
  void apply(double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, ExternalLoads& loads) const override {
    const PointState p = at_.at(q, &qd);
    const double force = contact(p).second;
    if (force == 0.0) return;
    const Eigen::Vector3d f = force * c_.normal;
    loads.link_wrenches.push_back({at_.link(), spatial::Wrench{f, at_.moment_of(p, f)}});
  }
  EnvironmentReading read(double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const override {
    const auto [d, force] = contact(at_.at(q, &qd));
    return {d > 0.0 ? 0.5 * c_.stiffness * d * d : 0.0, 0.0, force};
  }

 private:
  PlaneContact c_;
  LinkPoint at_;
};

class DeviceElement final : public EnvironmentElement {
 public:
  DeviceElement(const Device& d, std::shared_ptr<const SimbodyPlant> plant)
      : device_(d.params, d.link.value, d.point, [plant, link = d.link.value](const Eigen::VectorXd& q) {
          spatial::SE3 pose;
          (void)plant->frame_pose(q, FrameSpec{link, spatial::SE3{}}, pose);
          return pose;
        }) {}
  void apply(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, ExternalLoads& loads) const override {
    device_.apply(t, q, qd, loads);
  }
  EnvironmentReading read(double, const Eigen::VectorXd& q, const Eigen::VectorXd&) const override {
    const experiments::DeviceReading r = device_.read(q);
    return {r.energy, 0.0, r.force};
  }

 private:
  experiments::CollisionDevice device_;
};

/// Joint friction (viscous, and Coulomb regularised by tanh) and stops at
/// the position limits: a spring-damper that pushes only, outside a limit.
class JointElement final : public EnvironmentElement {
 public:
  struct Params {
    Eigen::VectorXd viscous, coulomb, lower, upper;
    double slip = 0.01, k_stop = 0.0, c_stop = 0.0;
  };
  explicit JointElement(Params p) : p_(std::move(p)) {}
  void apply(double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, ExternalLoads& loads) const override {
    Eigen::VectorXd tau = -p_.viscous.cwiseProduct(qd);
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      tau[i] -= p_.coulomb[i] * std::tanh(qd[i] / p_.slip);
      if (p_.k_stop > 0.0 && q[i] > p_.upper[i])
        tau[i] -= std::max(0.0, p_.k_stop * (q[i] - p_.upper[i]) + p_.c_stop * qd[i]);
      if (p_.k_stop > 0.0 && q[i] < p_.lower[i])
        tau[i] += std::max(0.0, p_.k_stop * (p_.lower[i] - q[i]) - p_.c_stop * qd[i]);
    }
    loads.joint_torques = tau;
  }
  EnvironmentReading read(double, const Eigen::VectorXd& q, const Eigen::VectorXd&) const override {
    EnvironmentReading r;
    for (Eigen::Index i = 0; p_.k_stop > 0.0 && i < q.size(); ++i) {
      const double pen = std::max({0.0, q[i] - p_.upper[i], p_.lower[i] - q[i]});
      r.energy += 0.5 * p_.k_stop * pen * pen;
    }
    return r;
  }

 private:
  Params p_;
};

}  // namespace

double wrench_envelope(const WrenchLoad& load, double t) noexcept {
  auto rise = [&](double x) {
    const double s = std::clamp(x / load.ramp, 0.0, 1.0);
    return s * s * (3.0 - 2.0 * s);
  };
  return std::min(rise(t - load.start), rise(load.end - t));
}

std::vector<std::shared_ptr<const EnvironmentElement>> make_environment(
    const Scenario& s, std::shared_ptr<const SimbodyPlant> kinematics, int dof, const Eigen::VectorXd& lower,
    const Eigen::VectorXd& upper) {
  std::vector<std::shared_ptr<const EnvironmentElement>> out;
  for (const WrenchLoad& w : s.wrenches) out.push_back(std::make_shared<WrenchElement>(w, kinematics));
  for (const PlaneContact& p : s.planes) out.push_back(std::make_shared<PlaneElement>(p, kinematics));
  for (const Device& d : s.devices) out.push_back(std::make_shared<DeviceElement>(d, kinematics));
  JointElement::Params j;
  j.viscous = j.coulomb = Eigen::VectorXd::Zero(dof);
  if (s.viscous_friction) s.viscous_friction->expand(dof, j.viscous);
  if (s.coulomb_friction) s.coulomb_friction->expand(dof, j.coulomb);
  j.lower = lower;
  j.upper = upper;
  j.slip = s.friction_velocity;
  j.k_stop = s.joint_limits ? s.limit_stiffness : 0.0;
  j.c_stop = s.limit_damping;
  if (j.k_stop > 0.0 || (j.viscous.array() != 0.0).any() || (j.coulomb.array() != 0.0).any())
    out.push_back(std::make_shared<JointElement>(std::move(j)));
  return out;
}

}  // namespace bondc::closedloop
