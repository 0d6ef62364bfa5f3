#pragma once
// Random inputs for the controller-kernel tests: poses, symmetric positive
// definite matrices with a chosen spread of eigenvalues, Jacobians and mass
// matrices of the generated iiwa at random configurations.

#include <cmath>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bondc/spatial/se3.h"
#include "robots/iiwa14.h"

namespace bondc::control::test {

class Random {
 public:
  explicit Random(unsigned seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  template <int R, int C>
  Eigen::Matrix<double, R, C> matrix(double scale) {
    Eigen::Matrix<double, R, C> m;
    for (Eigen::Index j = 0; j < C; ++j) {
      for (Eigen::Index i = 0; i < R; ++i) {
        m(i, j) = uniform(-scale, scale);
      }
    }
    return m;
  }

  Eigen::Vector3d vector(double scale) { return matrix<3, 1>(scale); }

  Eigen::Matrix3d rotation(double max_angle = M_PI) {
    Eigen::Vector3d axis = vector(1.0);
    while (axis.norm() < 1e-3) {
      axis = vector(1.0);
    }
    return Eigen::AngleAxisd(uniform(-max_angle, max_angle), axis.normalized()).toRotationMatrix();
  }

  spatial::SE3 pose(double reach) { return spatial::SE3{rotation(), vector(reach)}; }

  // Q diag(values) Q^T with a random orthogonal Q and eigenvalues spread
  // log-uniformly over [lo, hi]. Defined for D = 3 and 7 in
  // random_inputs.cpp (a QR decomposition per size, compiled once).
  template <int D>
  Eigen::Matrix<double, D, D> spd(double lo, double hi);

  // A configuration of the iiwa within its joint limits (shrunk by 5 %).
  robots::iiwa14::Vector iiwa_configuration() {
    robots::iiwa14::Vector q;
    for (int i = 0; i < robots::iiwa14::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      q[i] = 0.95 * uniform(robots::iiwa14::kLowerLimits[k], robots::iiwa14::kUpperLimits[k]);
    }
    return q;
  }

 private:
  std::mt19937_64 rng_;
};

// M(q)^-1 of the generated iiwa by LU (random_inputs.cpp, compiled once).
robots::iiwa14::Matrix iiwa_mass_matrix_inverse(const robots::iiwa14::Vector& q);

// The link ids the tests use as task frames: the flange (iiwa_link_ee) and
// the elbow (iiwa_link_4), as in experiment 1 (sec. 3.5.1).
inline spatial::SE3 iiwa_pose(const robots::iiwa14::Vector& q, int link) {
  return robots::iiwa14::link_poses(q)[static_cast<std::size_t>(link)];
}

// Body Jacobian of link `link` of the iiwa (eq. 3.2): column i is the twist
// of joint i (a z axis of link i + 1 in the URDF) expressed in the link frame,
// Ad(link_H_world) Ad(world_H_{i+1}) (0, z); zero for joints beyond the link.
// Checked against the generated flange Jacobian in the tests.
inline Eigen::Matrix<double, 6, robots::iiwa14::kDof> iiwa_body_jacobian(
    const robots::iiwa14::Vector& q, int link) {
  const auto poses = robots::iiwa14::link_poses(q);
  const spatial::SE3& world_H_b = poses[static_cast<std::size_t>(link)];
  Eigen::Matrix<double, 6, robots::iiwa14::kDof> J = Eigen::Matrix<double, 6, robots::iiwa14::kDof>::Zero();
  for (int i = 0; i < robots::iiwa14::kDof && i + 1 <= link; ++i) {
    const spatial::SE3& world_H_j = poses[static_cast<std::size_t>(i + 1)];
    const Eigen::Vector3d w = world_H_j.R.col(2);               // axis in world
    const Eigen::Vector3d v = -w.cross(world_H_j.p);            // spatial twist (v at world origin)
    // Body twist: Ad(b_H_world) = inverse adjoint of world_H_b.
    J.col(i).head<3>() = world_H_b.R.transpose() * (v - world_H_b.p.cross(w));
    J.col(i).tail<3>() = world_H_b.R.transpose() * w;
  }
  return J;
}

}  // namespace bondc::control::test
