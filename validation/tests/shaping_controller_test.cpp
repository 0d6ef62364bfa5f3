// The generated impedance-shaping controllers of models/bondgraphs/controllers
// (eqs. 3.60 and 3.64) against the same equations evaluated directly, and
// what their guards promise over a run of control cycles.
//  - Line (two tasks): the consistent Jacobian J^{2c} = J^2 N^{1T} (eqs.
//    3.18-3.20), the constrained task masses and eq. (3.25)'s K' = sum_j
//    gamma_j k u_j u_j^T by a plain eigen-decomposition, and the nullspace
//    damping beta_ns on the nullspace of B_q^su by an SVD: none of the
//    shaping kernels.
//  - Circle (three tasks): the kernels composed by hand, which checks the
//    wiring the compiler generates (priority order, rows, frames, gains).
//  - A fresh controller applies the stiffness it first asks for (nothing to
//    pay); afterwards every increase is paid from dissipation (the check)
//    or from the tank.

#include <cmath>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/cartesian_damping.h"
#include "bondc/control/cartesian_impedance.h"
#include "bondc/control/consistent_task_hierarchy.h"
#include "bondc/control/constrained_task_inertia.h"
#include "bondc/control/constrained_task_mass.h"
#include "bondc/control/joint_damping.h"
#include "bondc/control/trajectory_circle.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/trajectory_start.h"
#include "ch3_circle_shaping.h"
#include "ch3_circle_shaping_tank.h"
#include "ch3_line_shaping.h"
#include "bondc_robot_iiwa14.h"
#include "controller_samples.h"

namespace bondc {
namespace {

using Vector = Eigen::Matrix<double, 7, 1>;
using Matrix = Eigen::Matrix<double, 7, 7>;
using Jacobian = Eigen::Matrix<double, 6, 7>;
using experiments::starting_at;
using test::circle_q0;
using test::line_q0;
using test::model_gravity;
using test::Sampler;
using test::scientific;

constexpr double kRobotMass = 26.334, kMassRatio = 0.3;  // table F.1

// Eq. (3.25) for K = k I: the scaled stiffness along the principal
// directions of the consistent mobility `lambda_c_inv`, gamma_j = min(1, a
// m_rob / m_j) with m_j = 1 / (u_j^T Lambda^{-1} u_j) (eqs. 3.21, 3.24).
Eigen::Matrix3d textbook_ctm_stiffness(const Eigen::Matrix3d& lambda_c_inv, double k) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(lambda_c_inv);
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    const double mobility = std::max(eig.eigenvalues()[j], 0.0);
    const double gamma = std::min(1.0, kRobotMass * kMassRatio * mobility);
    K += gamma * k * eig.eigenvectors().col(j) * eig.eigenvectors().col(j).transpose();
  }
  return K;
}

// J^T B J of one task's eq. (3.34) damper designed for the stiffness its
// spring applies.
Matrix task_damping(const Jacobian& J, const Matrix& M_inv, const Eigen::Matrix3d& Kp, const Eigen::Matrix3d& Ke,
                    double zeta, control::CartesianDamping* out = nullptr) {
  control::CartesianDampingParams design;
  design.zeta_p = Eigen::Vector3d::Constant(Kp.isZero() ? 0.0 : zeta);
  design.zeta_eps = Eigen::Vector3d::Constant(Ke.isZero() ? 0.0 : zeta);
  const control::CartesianDamping d = control::cartesian_damping(J * M_inv * J.transpose(), Kp, Ke, design);
  if (out != nullptr) *out = d;
  return J.transpose() * d.B * J;
}

// Eq. (3.60): tau' = J^{1T} F^1 + J^{2T} F^{2'} - B_q' qd + g.
TEST(ShapingController, LineMatchesEq360FromTextbookFormulas) {
  namespace robot = controllers::robots::iiwa14;
  const Vector q0 = line_q0();
  const spatial::SE3 X0 = robot::pose_iiwa_link_ee(q0), elbow0 = robot::pose_iiwa_link_4(q0);
  const control::LineTrajectory line = control::LineTrajectory::experiment1(X0.p, X0.R);
  Sampler s(2028u);
  double worst = 0.0;
  int nullspace_dimension = 7;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector q = s.near(q0, 0.4), qd = s.velocity();
    const double t = s.uniform(0.0, 20.0);
    const Matrix M_inv = robot::mass_matrix(q).inverse();
    const Jacobian J1 = robot::body_jacobian_iiwa_link_ee(q), J2 = robot::body_jacobian_iiwa_link_4(q);
    const Eigen::Matrix<double, 3, 7> J1t = J1.topRows<3>(), J2t = J2.topRows<3>();
    const Eigen::Matrix3d Lambda1 = (J1t * M_inv * J1t.transpose()).inverse();
    const Matrix N1T = Matrix::Identity() - M_inv * J1t.transpose() * Lambda1 * J1t;  // eq. (3.15)^T
    const Eigen::Matrix<double, 3, 7> J2c = J2t * N1T;                                 // eq. (3.19)
    const Eigen::Matrix3d K1 = 1500.0 * Eigen::Matrix3d::Identity(), Z = Eigen::Matrix3d::Zero();
    const Eigen::Matrix3d K2 = textbook_ctm_stiffness(J2c * M_inv * J2c.transpose(), 500.0);
    const control::CartesianImpedance F1 =
        control::cartesian_impedance(robot::pose_iiwa_link_ee(q), spatial::SE3{X0.R, line.at(t).p}, K1, Z);
    const control::CartesianImpedance F2 = control::cartesian_impedance(robot::pose_iiwa_link_4(q), elbow0, K2, Z);
    const Matrix B_su = task_damping(J1, M_inv, K1, Z, 0.8) + task_damping(J2, M_inv, K2, Z, 0.8);
    // Eqs. (3.38)-(3.40): beta_ns on the singular vectors of B_q^su with
    // (numerically) zero singular value.
    const Eigen::JacobiSVD<Matrix> svd(B_su, Eigen::ComputeFullU);
    Matrix B_ns = Matrix::Zero();
    int dimension = 0;
    for (int k = 0; k < 7; ++k)
      if (svd.singularValues()[k] <= 1e-9 * svd.singularValues()[0]) {
        B_ns += 1.2 * svd.matrixU().col(k) * svd.matrixU().col(k).transpose();
        ++dimension;
      }
    nullspace_dimension = std::min(nullspace_dimension, dimension);
    const Vector direct = J1.transpose() * F1.wrench.vector() + J2.transpose() * F2.wrench.vector() -
                          (B_su + B_ns) * qd + robot::gravity_torques(q, model_gravity());
    auto generated = starting_at<controllers::Ch3LineShaping>(q0);  // fresh: its first stiffness is admitted
    Vector tau;
    generated.step(t, q, qd, tau);
    worst = std::max(worst, (tau - direct).norm() / direct.norm());
  }
  EXPECT_LT(worst, 1e-9);
  // Table F.1: nullspace dimension 2 (the elbow task has rank 2).
  EXPECT_EQ(nullspace_dimension, 2);
  RecordProperty("worst_relative_torque_difference", scientific(worst));
}

// Eq. (3.64): tau' = tau^1 + tau^2' + tau^3' - B_q' qd + g, tasks 2 and 3
// scaled under the tasks above (eq. 3.44) with b = 1400.
TEST(ShapingController, CircleMatchesEq364ComposedFromTheKernels) {
  namespace robot = controllers::robots::iiwa14;
  const Vector q0 = circle_q0();
  const spatial::SE3 X0 = robot::pose_iiwa_link_ee(q0), elbow0 = robot::pose_iiwa_link_4(q0);
  const control::CircleTrajectory circle = control::CircleTrajectory::experiment2(X0.p, X0.R);
  Sampler s(2028u);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector q = s.near(q0, 0.4), qd = s.velocity();
    const double t = s.uniform(0.0, 25.0);
    const Matrix M_inv = robot::mass_matrix(q).inverse();
    const Jacobian J1 = robot::body_jacobian_iiwa_link_ee(q), J2 = robot::body_jacobian_iiwa_link_4(q);
    const spatial::SE3 X = robot::pose_iiwa_link_ee(q);
    control::ConsistentTaskHierarchy<7> h(M_inv);
    (void)h.add(J1, control::TaskRows::kTranslation);
    const control::ConsistentTask<7> t2 = h.add(J2, control::TaskRows::kTranslation);
    const control::ConsistentTask<7> t3 = h.add(J1, control::TaskRows::kRotation);
    const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity(), Z = Eigen::Matrix3d::Zero();
    const Eigen::Matrix3d K2 = control::constrained_task_mass(t2.lambda_c_inv.topLeftCorner<3, 3>(),
                                                              t2.lambda_inv.topLeftCorner<3, 3>(), 800.0 * I3,
                                                              kRobotMass, kMassRatio)
                                   .K_scaled;
    const Eigen::Matrix3d K3 = control::constrained_task_inertia(t3.lambda_c_inv.bottomRightCorner<3, 3>(),
                                                                 t3.lambda_inv.bottomRightCorner<3, 3>(), 60.0 * I3,
                                                                 1400.0)
                                   .K_scaled;
    const control::CartesianImpedance F1 =
        control::cartesian_impedance(X, spatial::SE3{X0.R, circle.at(t).p}, 1500.0 * I3, Z);
    const control::CartesianImpedance F2 = control::cartesian_impedance(robot::pose_iiwa_link_4(q), elbow0, K2, Z);
    const control::CartesianImpedance F3 = control::cartesian_impedance(X, X0, Z, K3);
    const Matrix B_su = task_damping(J1, M_inv, 1500.0 * I3, Z, 0.6) + task_damping(J2, M_inv, K2, Z, 0.6) +
                        task_damping(J1, M_inv, Z, K3, 0.6);
    const Matrix B_q = control::complete_nullspace_damping<7>(B_su, 1.2).B_q;
    const Vector direct = J1.transpose() * (F1.wrench.vector() + F3.wrench.vector()) +
                          J2.transpose() * F2.wrench.vector() - B_q * qd + robot::gravity_torques(q, model_gravity());
    auto generated = starting_at<controllers::Ch3CircleShaping>(q0);
    Vector tau;
    generated.step(t, q, qd, tau);
    worst = std::max(worst, (tau - direct).norm() / direct.norm());
  }
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_relative_torque_difference", scientific(worst));
}

// A smooth joint motion through the workspace, sampled at the 5 ms control
// period: every joint swings by up to 0.4 rad at its own frequency.
struct Swing {
  Vector q0, amplitude, omega;
  explicit Swing(const Vector& q) : q0(q) {
    for (int i = 0; i < 7; ++i) {
      amplitude[i] = 0.15 + 0.04 * i;
      omega[i] = 1.3 + 0.35 * i;
    }
  }
  Vector q(double t) const { return q0 + amplitude.cwiseProduct((omega * t).array().sin().matrix()); }
  Vector qd(double t) const {
    return amplitude.cwiseProduct(omega).cwiseProduct((omega * t).array().cos().matrix());
  }
};

// Fig. 3.8 in the sampled form: an increase is admitted only when the
// energy the dampers dissipated over the last period covers it, so no cycle
// injects more than it was credited.
TEST(ShapingController, CheckPaysEveryIncreaseFromTheLastPeriodsDissipation) {
  auto c = starting_at<controllers::Ch3CircleShaping>(circle_q0());
  const Swing swing(circle_q0());
  double injected = 0.0, dissipated = 0.0, worst_excess = -1.0;
  int suspended = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.005 * k;
    controllers::Ch3CircleShaping::Telemetry tm;
    Vector tau;
    c.step(t, swing.q(t), swing.qd(t), tau, &tm);
    injected += tm.check_injected;
    dissipated += tm.check_dissipated;
    worst_excess = std::max(worst_excess, tm.check_injected - tm.check_dissipated);
    suspended += (static_cast<std::uint32_t>(tm.flags) & control::Flags(control::Flag::kSuspended).bits()) ? 1 : 0;
    ASSERT_GE(tm.check_budget, 0.0);
  }
  EXPECT_LE(worst_excess, 1e-12);
  EXPECT_LE(injected, dissipated);
  EXPECT_GT(dissipated, 0.0);
  RecordProperty("injected_J", scientific(injected));
  RecordProperty("dissipated_J", scientific(dissipated));
  RecordProperty("suspended_cycles_of_2000", std::to_string(suspended));
}

// The tank-wrapped controller: the level stays in [T_min, T_max] and
// changes only by what flowed in (dissipation) and out (admitted
// increases), less what spilled at T_max.
TEST(ShapingController, TankLevelIsItsBalance) {
  auto c = starting_at<controllers::Ch3CircleShapingTank>(circle_q0());
  const Swing swing(circle_q0());
  double level = 0.5, worst_gain = -1.0;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.005 * k;
    controllers::Ch3CircleShapingTank::Telemetry tm;
    Vector tau;
    c.step(t, swing.q(t), swing.qd(t), tau, &tm);
    ASSERT_GE(tm.shaping_tank_level, 0.01);
    ASSERT_LE(tm.shaping_tank_level, 1.0);
    // Never more than the balance (less when it spilled).
    worst_gain = std::max(worst_gain,
                          tm.shaping_tank_level - (level + tm.shaping_tank_dissipated - tm.shaping_tank_injected));
    level = tm.shaping_tank_level;
  }
  EXPECT_LE(worst_gain, 1e-12);
  RecordProperty("final_level_J", scientific(level));
}

}  // namespace
}  // namespace bondc
