#pragma once
/// @file
/// Simple impedance superposition (dissertation eq. 3.57 and 3.62) with
/// gravity compensation, written by hand on the generated kinematics and
/// dynamics: the reference the generated superposition controllers are
/// checked against (validation/tests/controller_test.cpp).
///
/// Tasks, each optional (stiffness 0 switches it off):
///  1. flange position on a trajectory: U_1 = 1/2 k_1 |p - p_d(t)|^2;
///  2. elbow point held at its initial position: U_2 = 1/2 k_2 |p_e - p_e0|^2;
///  3. flange orientation held: U_3 = 2 k_3 |eps|^2 (eq. 3.8 for K = k_3 I),
///     eps the vector part of the unit quaternion of R R_d^T.
/// Torque: tau = sum_i J_i^T (-dU_i/dx_i - B_i J_i qd) - beta qd + g(q), with
/// the damping of each task from eq. (3.34) for an isotropic stiffness,
/// B_i = 2 zeta_i sqrt(k_i) Lambda_i^{1/2}, Lambda_i = (J_i M^-1 J_i^T)^-1 of
/// the task's 3 rows (translational or rotational), its eigenvalues clamped
/// to at most 1e4 kg (kg m^2) near singularities (flag "clamped"). Damping
/// acts on the task's absolute velocity J_i qd (eq. 3.55), not on the
/// velocity error. Coriolis terms are not compensated (as in sec. 3.5).
/// step() is noexcept and allocates nothing.

#include <cmath>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "bondc/control/trajectory_reference.h"

namespace bondc::experiments {

/// Gains of the stand-in (SI).
struct SuperpositionGains {
  /// Translational stiffness of the flange task, N/m, and damping ratio.
  double k_flange = 1500.0;
  double zeta_flange = 0.8;
  /// Translational stiffness of the elbow task, N/m (0: no elbow task).
  double k_elbow = 0.0;
  double zeta_elbow = 0.8;
  /// Rotational stiffness of the flange orientation task, N m/rad (0: none).
  double k_rotation = 0.0;
  double zeta_rotation = 0.8;
  /// Joint damping beta_ns, N m s/rad.
  double beta = 0.0;
};

/// One control cycle's telemetry (energies J, powers W, errors m or rad).
struct SuperpositionTelemetry {
  double e_flange = 0.0;    ///< |p - p_d|, m
  double e_elbow = 0.0;     ///< |p_e - p_e0|, m
  double e_rotation = 0.0;  ///< rotation angle of R R_d^T, rad
  double u_flange = 0.0;    ///< U_1, J
  double u_elbow = 0.0;     ///< U_2, J
  double u_rotation = 0.0;  ///< U_3, J
  double storage = 0.0;     ///< S = U_1 + U_2 + U_3, J
  double storage_rate = 0.0;    ///< dS/dt at the sample, W
  double supplied_power = 0.0;  ///< -tau_c^T qd, tau_c = tau - g(q), W
  double dissipated_power = 0.0;  ///< qd^T (sum J^T B J + beta I) qd, W
  double kinetic = 0.0;     ///< T = 1/2 qd^T M qd, J
  double l_c = 0.0;         ///< T + S (eq. 4.8 without joint potential), J
  double flags = 0.0;       ///< 1 when a Lambda eigenvalue was clamped

  /// Calls f(name, value) for every field, in a fixed order.
  template <class F>
  void for_each(F&& f) const {
    f(std::string_view("e_flange"), e_flange);
    f(std::string_view("e_elbow"), e_elbow);
    f(std::string_view("e_rotation"), e_rotation);
    f(std::string_view("u_flange"), u_flange);
    f(std::string_view("u_elbow"), u_elbow);
    f(std::string_view("u_rotation"), u_rotation);
    f(std::string_view("storage"), storage);
    f(std::string_view("storage_rate"), storage_rate);
    f(std::string_view("supplied_power"), supplied_power);
    f(std::string_view("dissipated_power"), dissipated_power);
    f(std::string_view("kinetic"), kinetic);
    f(std::string_view("l_c"), l_c);
    f(std::string_view("flags"), flags);
  }
};

/// The stand-in on robot traits `Robot` (e.g. Iiwa14Model) following the
/// flange trajectory `Trajectory` (at(t) -> control::CartesianReference).
template <class Robot, class Trajectory>
class SuperpositionStandin {
 public:
  using Vector = typename Robot::Vector;
  using Telemetry = SuperpositionTelemetry;
  static constexpr int kDof = Robot::kDof;

  /// Holds the elbow at its position at q0 and the flange orientation at
  /// the trajectory's.
  SuperpositionStandin(const SuperpositionGains& gains, const Trajectory& trajectory,
                       const Vector& q0) noexcept
      : gains_(gains), trajectory_(trajectory), elbow0_(Robot::elbow_point(q0)) {}

  void step(double t, const Vector& q, const Vector& qd, Vector& tau) noexcept {
    step(t, q, qd, tau, nullptr);
  }

  void step(double t, const Vector& q, const Vector& qd, Vector& tau,
            Telemetry* telemetry) noexcept {
    using Mat3 = Eigen::Matrix3d;
    using Rows = Eigen::Matrix<double, 3, kDof>;
    const control::CartesianReference ref = trajectory_.at(t);
    const typename Robot::Matrix M = Robot::mass(q);
    const typename Robot::Matrix Minv = M.inverse();
    const spatial::SE3 X = Robot::flange_pose(q);
    const typename Robot::Jacobian J = Robot::flange_jacobian(q);
    Telemetry tm;
    bool clamped = false;
    // B = 2 zeta sqrt(k) Lambda^{1/2}, Lambda^{-1} = J M^-1 J^T.
    const auto damping = [&](const Rows& Ji, double k, double zeta) -> Mat3 {
      const Mat3 mobility = Ji * Minv * Ji.transpose();
      const Eigen::SelfAdjointEigenSolver<Mat3> es(mobility);
      Eigen::Vector3d s;
      for (int j = 0; j < 3; ++j) {
        const double mu = es.eigenvalues()[j];
        if (!(mu > kMinMobility)) {
          clamped = true;
        }
        s[j] = 1.0 / std::sqrt(mu > kMinMobility ? mu : kMinMobility);
      }
      return 2.0 * zeta * std::sqrt(k) * es.eigenvectors() * s.asDiagonal() *
             es.eigenvectors().transpose();
    };
    Vector tau_c = -gains_.beta * qd;
    double dissipated = gains_.beta * qd.squaredNorm();
    if (gains_.k_flange > 0.0) {
      const Rows Jv = J.template topRows<3>();
      const Eigen::Vector3d v = Jv * qd;
      const Eigen::Vector3d dp = X.p - ref.p;
      const Mat3 B = damping(Jv, gains_.k_flange, gains_.zeta_flange);
      tau_c += Jv.transpose() * (-gains_.k_flange * dp - B * v);
      dissipated += v.dot(B * v);
      tm.e_flange = dp.norm();
      tm.u_flange = 0.5 * gains_.k_flange * dp.squaredNorm();
      tm.storage_rate += gains_.k_flange * dp.dot(v - ref.v);
    }
    if (gains_.k_elbow > 0.0) {
      const Rows Je = Robot::elbow_jacobian(q);
      const Eigen::Vector3d v = Je * qd;
      const Eigen::Vector3d dp = Robot::elbow_point(q) - elbow0_;
      const Mat3 B = damping(Je, gains_.k_elbow, gains_.zeta_elbow);
      tau_c += Je.transpose() * (-gains_.k_elbow * dp - B * v);
      dissipated += v.dot(B * v);
      tm.e_elbow = dp.norm();
      tm.u_elbow = 0.5 * gains_.k_elbow * dp.squaredNorm();
      tm.storage_rate += gains_.k_elbow * dp.dot(v);
    }
    if (gains_.k_rotation > 0.0) {
      const Rows Jw = J.template bottomRows<3>();
      const Eigen::Vector3d w = Jw * qd;
      Eigen::Quaterniond qe(Mat3(X.R * ref.R.transpose()));
      if (qe.w() < 0.0) {
        qe.coeffs() = -qe.coeffs();
      }
      const Eigen::Vector3d eps = qe.vec();
      const double eta = qe.w();
      // U = 2 k |eps|^2 = k (1 - cos theta); its moment in world axes is
      // -2 k eta eps and dU/dt = 2 k eta eps . (w - w_d).
      const Mat3 B = damping(Jw, gains_.k_rotation, gains_.zeta_rotation);
      tau_c += Jw.transpose() * (-2.0 * gains_.k_rotation * eta * eps - B * w);
      dissipated += w.dot(B * w);
      tm.e_rotation = 2.0 * std::atan2(eps.norm(), eta);
      tm.u_rotation = 2.0 * gains_.k_rotation * eps.squaredNorm();
      tm.storage_rate += 2.0 * gains_.k_rotation * eta * eps.dot(w - ref.w);
    }
    tau = tau_c + Robot::gravity(q);
    if (telemetry != nullptr) {
      tm.storage = tm.u_flange + tm.u_elbow + tm.u_rotation;
      tm.supplied_power = -tau_c.dot(qd);
      tm.dissipated_power = dissipated;
      tm.kinetic = 0.5 * qd.dot(M * qd);
      tm.l_c = tm.kinetic + tm.storage;
      tm.flags = clamped ? 1.0 : 0.0;
      *telemetry = tm;
    }
  }

 private:
  // Smallest eigenvalue of J M^-1 J^T used (1/kg or 1/(kg m^2)).
  static constexpr double kMinMobility = 1e-4;
  SuperpositionGains gains_;
  Trajectory trajectory_;
  Eigen::Vector3d elbow0_;
};

}  // namespace bondc::experiments
