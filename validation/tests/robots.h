#pragma once
// The generated robots under test, as traits, and reproducible random samples
// of their joint space.

#include <cmath>
#include <random>

#include <Eigen/Core>

#include "robots/iiwa14.h"
#include "robots/planar_2link.h"
#include "robots/planar_3r.h"

namespace bondc::test {

// BONDC_TEST_ROBOT_TRAITS(Name, ns, urdf, frame) defines a struct with the
// generated functions of namespace ns and the declared frame's functions.
// (Kept defined: tests with build-time generated robots use it too.) A test
// in an anonymous namespace may not read every constant; clang would warn.
#define BONDC_TEST_ROBOT_TRAITS(NAME, NS, URDF, FRAME)                                              \
  struct NAME {                                                                                     \
    static constexpr int kDof = NS::kDof;                                                           \
    using Vector = NS::Vector;                                                                      \
    [[maybe_unused]] static constexpr const char* kUrdf = URDF;                                     \
    [[maybe_unused]] static constexpr const char* kFrame = #FRAME;                                  \
    [[maybe_unused]] static constexpr const auto& kLower = NS::kLowerLimits;                        \
    [[maybe_unused]] static constexpr const auto& kUpper = NS::kUpperLimits;                        \
    [[maybe_unused]] static constexpr const auto& kHasLimits = NS::kHasPositionLimits;              \
    [[maybe_unused]] static constexpr const auto& kJointNames = NS::kJointNames;                    \
    static NS::Matrix M(const Vector& q) noexcept { return NS::mass_matrix(q); }                    \
    static Vector g(const Vector& q) noexcept { return NS::gravity_torques(q); }                    \
    static double U(const Vector& q) noexcept { return NS::potential_energy(q); }                   \
    static Vector dT(const Vector& q, const Vector& qd) noexcept {                                  \
      return NS::kinetic_energy_gradient(q, qd);                                                    \
    }                                                                                               \
    static auto links(const Vector& q) noexcept { return NS::link_poses(q); }                       \
    [[maybe_unused]] static constexpr const auto& kLinkNames = NS::kLinkNames;                      \
    static Vector c(const Vector& q, const Vector& qd) noexcept {                                   \
      return NS::coriolis_torques(q, qd);                                                           \
    }                                                                                               \
    static Vector id(const Vector& q, const Vector& qd, const Vector& qdd) noexcept {               \
      return NS::inverse_dynamics(q, qd, qdd);                                                      \
    }                                                                                               \
    static spatial::SE3 pose(const Vector& q) noexcept { return NS::pose_##FRAME(q); }              \
    static NS::Jacobian Jb(const Vector& q) noexcept { return NS::body_jacobian_##FRAME(q); }       \
    static NS::Jacobian Jh(const Vector& q) noexcept {                                              \
      return NS::hybrid_jacobian_##FRAME(q);                                                        \
    }                                                                                               \
  }

BONDC_TEST_ROBOT_TRAITS(Iiwa14, bondc::robots::iiwa14, "models/robots/iiwa14.urdf", iiwa_link_ee);
BONDC_TEST_ROBOT_TRAITS(Planar3R, bondc::robots::planar_3r, "models/robots/planar_3r.urdf", tip);
BONDC_TEST_ROBOT_TRAITS(Planar2Link, bondc::robots::planar_2link, "models/robots/planar_2link.urdf",
                   tool);

/// Draws configurations uniformly within the joint limits ([-pi, pi] for
/// joints without limits), and velocities/accelerations uniformly in
/// [-scale, scale], from a fixed seed.
template <class Robot>
class Sampler {
 public:
  using Vector = typename Robot::Vector;
  explicit Sampler(unsigned seed) : rng_(seed) {}

  Vector configuration() {
    Vector q;
    for (int i = 0; i < Robot::kDof; ++i) {
      const auto u = static_cast<std::size_t>(i);
      const double lo = Robot::kHasLimits[u] ? Robot::kLower[u] : -M_PI;
      const double hi = Robot::kHasLimits[u] ? Robot::kUpper[u] : M_PI;
      q[i] = std::uniform_real_distribution<double>(lo, hi)(rng_);
    }
    return q;
  }

  Vector symmetric(double scale) {
    Vector v;
    for (int i = 0; i < Robot::kDof; ++i) {
      v[i] = std::uniform_real_distribution<double>(-scale, scale)(rng_);
    }
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

/// max |a - b| / max |b|: the error relative to the reference's largest entry.
/// A zero reference must be matched exactly (returns the absolute error).
template <class A, class B>
double relative_error(const A& a, const B& b) {
  const double scale = b.cwiseAbs().maxCoeff();
  const double diff = (a - b).cwiseAbs().maxCoeff();
  return scale > 0.0 ? diff / scale : diff;
}

}  // namespace bondc::test
