#include "bondc/experiments/collision_device.h"

#include <cmath>
#include <limits>
#include <utility>

namespace bondc::experiments {

CollisionDevice::CollisionDevice(const CollisionDeviceParams& params, std::string link,
                                 const Eigen::Vector3d& link_p_contact, LinkPose world_H_link)
    : params_(params), link_(std::move(link)), link_p_contact_(link_p_contact),
      world_H_link_(std::move(world_H_link)) {
  params_.normal.normalize();
}

double CollisionDevice::pad_force(double d) const noexcept {
  const double h = params_.pad_thickness;
  if (!(d > 0.0)) {
    return 0.0;
  }
  if (d >= h) {
    return std::numeric_limits<double>::infinity();
  }
  return params_.pad_stiffness * d * d / (h - d);
}

double CollisionDevice::pad_compression(double force) const noexcept {
  if (!(force > 0.0)) {
    return 0.0;
  }
  const double kp = params_.pad_stiffness;
  const double h = params_.pad_thickness;
  // Root of kp d^2 + F d - F h = 0 in [0, h), in the form without
  // cancellation: d = 2 F h / (F + sqrt(F^2 + 4 kp h F)).
  return 2.0 * force * h / (force + std::sqrt(force * force + 4.0 * kp * h * force));
}

double CollisionDevice::series_pad_compression(double delta) const noexcept {
  if (!(delta > 0.0)) {
    return 0.0;
  }
  const double ks = params_.spring_stiffness;
  const double kp = params_.pad_stiffness;
  const double h = params_.pad_thickness;
  // (kp - ks) d^2 + ks (delta + h) d - ks delta h = 0; the discriminant is
  // ks (ks (delta - h)^2 + 4 kp delta h) >= 0 and the root in [0, min(delta, h))
  // is 2 c / (b + sqrt(disc)) with b = ks (delta + h), c = ks delta h.
  const double b = ks * (delta + h);
  const double disc = ks * (ks * (delta - h) * (delta - h) + 4.0 * kp * delta * h);
  return 2.0 * ks * delta * h / (b + std::sqrt(disc));
}

double CollisionDevice::force(double delta) const noexcept {
  if (!(delta > 0.0)) {
    return 0.0;
  }
  return params_.spring_stiffness * (delta - series_pad_compression(delta));
}

double CollisionDevice::energy(double delta) const noexcept {
  if (!(delta > 0.0)) {
    return 0.0;
  }
  const double d = series_pad_compression(delta);
  const double f = params_.spring_stiffness * (delta - d);
  const double h = params_.pad_thickness;
  const double pad = params_.pad_stiffness * (-h * d - 0.5 * d * d - h * h * std::log1p(-d / h));
  return 0.5 * f * f / params_.spring_stiffness + pad;
}

DeviceReading CollisionDevice::read(const Eigen::VectorXd& q) const {
  DeviceReading r;
  const spatial::SE3 X = world_H_link_(q);
  r.contact_point = X.p + X.R * link_p_contact_;
  r.penetration = params_.normal.dot(r.contact_point - params_.surface_point);
  if (r.penetration > 0.0) {
    r.pad_compression = series_pad_compression(r.penetration);
    r.spring_compression = r.penetration - r.pad_compression;
    r.force = params_.spring_stiffness * r.spring_compression;
    r.energy = energy(r.penetration);
  }
  return r;
}

void CollisionDevice::apply(double /*t*/, const Eigen::VectorXd& q, const Eigen::VectorXd& /*qd*/,
                            validation::ExternalLoads& loads) const {
  const spatial::SE3 X = world_H_link_(q);
  const Eigen::Vector3d c = X.p + X.R * link_p_contact_;
  const double delta = params_.normal.dot(c - params_.surface_point);
  if (!(delta > 0.0)) {
    return;
  }
  const Eigen::Vector3d f = -force(delta) * params_.normal;
  spatial::Wrench w;
  w.f = f;
  w.m = (c - X.p).cross(f);  // moment about the link origin
  loads.link_wrenches.push_back({link_, w});
}

}  // namespace bondc::experiments
