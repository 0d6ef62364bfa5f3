// The generated nullspace-projection controllers of
// models/bondgraphs/controllers (eqs. 3.58 and 3.63) against the same
// equations evaluated directly: each task's spring and damper from the
// kernels (as the superposition controllers, checked in controller_test.cpp),
// composed with textbook projectors N = I - J^T Jbar^T, Jbar = M^-1 J^T
// (J M^-1 J^T)^+ (eqs. 3.13, 3.15), the generalised inverse by a complete
// orthogonal decomposition rather than the kernel's truncated
// eigen-decomposition, with plain (J^T F) and decoupled (J^T Lambda F,
// the DynamicDecoupling element) task torques. Also the priority itself: the
// torques below a dynamically consistent projector do not accelerate the
// task above it, and the decoupled flange task moves as its task mass.

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/cartesian_damping.h"
#include "bondc/control/cartesian_impedance.h"
#include "bondc/control/trajectory_circle.h"
#include "bondc/control/trajectory_line.h"
#include "bondc/experiments/trajectory_start.h"
#include "bondc_robot_iiwa14.h"
#include "controller_samples.h"
#include "ch3_circle_nullspace.h"
#include "ch3_circle_nullspace_decoupled.h"
#include "ch3_line_nullspace.h"
#include "ch3_line_nullspace_decoupled.h"
#include "ch3_line_superposition.h"

namespace bondc {
namespace {

using Vector = Eigen::Matrix<double, 7, 1>;
using Matrix = Eigen::Matrix<double, 7, 7>;
using Jacobian = Eigen::Matrix<double, 6, 7>;
using test::circle_q0;
using test::line_q0;
using test::model_gravity;
using test::Sampler;
using test::scientific;
using experiments::starting_at;

// Eq. (3.15) for the rows `rows` (0: translation, 3: rotation) of the body
// Jacobian J, with Lambda = (J M^-1 J^T)^+ by a complete orthogonal
// decomposition: the elbow task has rank 2 everywhere (the origin of
// iiwa_link_4 lies on joint 3's and joint 4's axes), so (J M^-1 J^T)^-1 does
// not exist. Singular values below 1e-9 of the largest count as zero (the
// structural one is ~1e-17; the others are above 1e-3).
Matrix textbook_projector(const Jacobian& J, int rows, const Matrix& M_inv) {
  const Eigen::MatrixXd Jt = J.middleRows(rows, 3);
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Jt * M_inv * Jt.transpose());
  cod.setThreshold(1e-9);
  const Eigen::MatrixXd J_bar = M_inv * Jt.transpose() * cod.pseudoInverse();
  return Matrix::Identity() - Jt.transpose() * J_bar.transpose();
}

// F - B J qd of one task: the spring's wrench (eq. 3.8, D.7, D.14) and the
// eq. (3.34) damper for its stiffness, on the frame's body twist.
Eigen::Matrix<double, 6, 1> task_wrench(const spatial::SE3& X, const Jacobian& J, const spatial::SE3& equilibrium,
                                        const Matrix& M_inv, const Vector& qd, double k_p, double k_eps, double zeta) {
  const Eigen::Matrix3d Kp = k_p * Eigen::Matrix3d::Identity(), Ke = k_eps * Eigen::Matrix3d::Identity();
  const control::CartesianImpedance spring = control::cartesian_impedance(X, equilibrium, Kp, Ke);
  control::CartesianDampingParams design;
  design.zeta_p = Eigen::Vector3d::Constant(k_p > 0.0 ? zeta : 0.0);
  design.zeta_eps = Eigen::Vector3d::Constant(k_eps > 0.0 ? zeta : 0.0);
  const control::CartesianDamping damper = control::cartesian_damping(J * M_inv * J.transpose(), Kp, Ke, design);
  return spring.wrench.vector() - damper.B * (J * qd);
}

// J^T (F - B J qd): the plain task torque.
Vector task_torque(const spatial::SE3& X, const Jacobian& J, const spatial::SE3& equilibrium, const Matrix& M_inv,
                   const Vector& qd, double k_p, double k_eps, double zeta) {
  return J.transpose() * task_wrench(X, J, equilibrium, M_inv, qd, k_p, k_eps, zeta);
}

// J_t^T Lambda_t (F - B J qd)_t / lambda_d: the decoupled torque of a task
// on the translation rows (k_eps = 0, lambda_d the task mass) or the
// rotation rows (k_p = 0, the task inertia), sec. 3.5, with Lambda_t =
// (J_t M^-1 J_t^T)^+ by the complete orthogonal decomposition of
// textbook_projector().
Vector decoupled_torque(const spatial::SE3& X, const Jacobian& J, const spatial::SE3& equilibrium,
                        const Matrix& M_inv, const Vector& qd, double k_p, double k_eps, double zeta,
                        double lambda_d) {
  const int rows = k_p > 0.0 ? 0 : 3;
  const Eigen::MatrixXd Jt = J.middleRows(rows, 3);
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(Jt * M_inv * Jt.transpose());
  cod.setThreshold(1e-9);
  const Eigen::Vector3d F = task_wrench(X, J, equilibrium, M_inv, qd, k_p, k_eps, zeta).segment<3>(rows);
  return Jt.transpose() * (cod.pseudoInverse() * F) / lambda_d;
}

// What a line controller is checked for.
struct LineCheck {
  double worst = 0.0;       // relative torque difference to eq. (3.58)
  double worst_leak = 0.0;  // relative flange acceleration from the subordinate terms
};

// Eq. (3.58), tau = tau^1 + N^1 (tau^2 - N^2 beta qd) + g, with each task's
// torque from `task(X, J, equilibrium, M_inv, qd, k_p, zeta)`, against the
// generated `Controller` over 300 states near q0; and the priority: what the
// subordinate elements add does not accelerate the flange (J M^-1 N^1 = 0 on
// the translation rows).
template <class Controller, class TaskTorque>
LineCheck check_line(TaskTorque task, unsigned seed) {
  namespace robot = controllers::robots::iiwa14;
  const Vector q0 = line_q0();
  const spatial::SE3 X0 = robot::pose_iiwa_link_ee(q0), elbow0 = robot::pose_iiwa_link_4(q0);
  auto generated = starting_at<Controller>(q0);
  const control::LineTrajectory line = control::LineTrajectory::experiment1(X0.p, X0.R);
  Sampler s(seed);
  LineCheck out;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector q = s.near(q0, 0.4), qd = s.velocity();
    const double t = s.uniform(0.0, 20.0);
    const Matrix M_inv = robot::mass_matrix(q).inverse();
    const Jacobian J1 = robot::body_jacobian_iiwa_link_ee(q), J2 = robot::body_jacobian_iiwa_link_4(q);
    const Vector tau1 = task(robot::pose_iiwa_link_ee(q), J1, spatial::SE3{X0.R, line.at(t).p}, M_inv, qd, 1500.0, 0.8);
    const Vector tau2 = task(robot::pose_iiwa_link_4(q), J2, elbow0, M_inv, qd, 500.0, 0.8);
    const Matrix N1 = textbook_projector(J1, 0, M_inv), N2 = textbook_projector(J2, 0, M_inv);
    const Vector below = N1 * (tau2 - N2 * (1.2 * qd));
    const Vector direct = tau1 + below + robot::gravity_torques(q, model_gravity());
    Vector tau;
    generated.step(t, q, qd, tau);
    out.worst = std::max(out.worst, (tau - direct).norm() / direct.norm());
    out.worst_leak = std::max(out.worst_leak, (J1.topRows<3>() * M_inv * below).norm() /
                                                  (J1.topRows<3>() * M_inv * (tau2 - 1.2 * qd)).norm());
  }
  return out;
}

// Eq. (3.58) with the plain task torques: tau = tau^1 - tau_B^1 + N^1
// (tau^2 - tau_B^2 - N^2 beta qd) + g.
TEST(NullspaceController, LineMatchesEq358WithTextbookProjectors) {
  const LineCheck c = check_line<controllers::Ch3LineNullspace>(
      [](const spatial::SE3& X, const Jacobian& J, const spatial::SE3& e, const Matrix& M_inv, const Vector& qd,
         double k_p, double zeta) { return task_torque(X, J, e, M_inv, qd, k_p, 0.0, zeta); },
      2027u);
  // Both generalised inverses are backward stable: ~kappa eps (measured
  // ~1e-15).
  EXPECT_LT(c.worst, 1e-9);
  EXPECT_LT(c.worst_leak, 1e-9);
  RecordProperty("worst_relative_torque_difference", scientific(c.worst));
  RecordProperty("worst_relative_task_acceleration_leak", scientific(c.worst_leak));
}

// Eq. (3.58) as printed, with the hats: each task's wrench scaled by its
// task inertia (task mass 1 kg, F^ = Lambda F).
TEST(NullspaceController, DecoupledLineMatchesEq358WithTextbookTaskInertias) {
  const LineCheck c = check_line<controllers::Ch3LineNullspaceDecoupled>(
      [](const spatial::SE3& X, const Jacobian& J, const spatial::SE3& e, const Matrix& M_inv, const Vector& qd,
         double k_p, double zeta) { return decoupled_torque(X, J, e, M_inv, qd, k_p, 0.0, zeta, 1.0); },
      2028u);
  EXPECT_LT(c.worst, 1e-9);
  EXPECT_LT(c.worst_leak, 1e-9);
  RecordProperty("worst_relative_torque_difference", scientific(c.worst));
  RecordProperty("worst_relative_task_acceleration_leak", scientific(c.worst_leak));
}

// The decoupling's purpose: with the wrench scaled by Lambda Lambda_d^-1,
// the flange's acceleration from its own task torque is Lambda_d^-1 F on the
// translation rows, J_p M^-1 J_p^T Lambda_p F / m_d = F / m_d wherever
// Lambda_p is invertible. Checked on the generated controller's torque with
// the other tasks' contribution and gravity removed (the flange task alone is
// the difference of two steps whose subordinate terms are equal).
TEST(NullspaceController, DecouplingGivesTheFlangeTheTaskMass) {
  namespace robot = controllers::robots::iiwa14;
  const Vector q0 = line_q0();
  const spatial::SE3 X0 = robot::pose_iiwa_link_ee(q0);
  const control::LineTrajectory line = control::LineTrajectory::experiment1(X0.p, X0.R);
  Sampler s(2029u);
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Vector q = s.near(q0, 0.4);
    const double t1 = s.uniform(0.0, 3.0), t2 = s.uniform(0.0, 3.0);
    // At rest, two equilibria: only the flange spring's wrench differs.
    auto a = starting_at<controllers::Ch3LineNullspaceDecoupled>(q0);
    auto b = starting_at<controllers::Ch3LineNullspaceDecoupled>(q0);
    Vector tau_a, tau_b;
    a.step(t1, q, Vector::Zero(), tau_a);
    b.step(t2, q, Vector::Zero(), tau_b);
    const spatial::SE3 X = robot::pose_iiwa_link_ee(q);
    const Jacobian J1 = robot::body_jacobian_iiwa_link_ee(q);
    const Eigen::Vector3d dF =
        control::cartesian_impedance(X, spatial::SE3{X0.R, line.at(t1).p}, 1500.0 * Eigen::Matrix3d::Identity(),
                                     Eigen::Matrix3d::Zero()).wrench.vector().head<3>() -
        control::cartesian_impedance(X, spatial::SE3{X0.R, line.at(t2).p}, 1500.0 * Eigen::Matrix3d::Identity(),
                                     Eigen::Matrix3d::Zero()).wrench.vector().head<3>();
    if (dF.norm() < 1.0) continue;
    const Eigen::Vector3d acceleration = J1.topRows<3>() * robot::mass_matrix(q).inverse() * (tau_a - tau_b);
    worst = std::max(worst, (acceleration - dF / 1.0).norm() / dF.norm());
  }
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_relative_acceleration_difference", scientific(worst));
}

// The worst relative difference of the generated circle `Controller`'s
// torque from eq. (3.63), tau = tau^1 + N^1 (tau^2 + N^2 tau^3) + g with
// table F.2's nullspace-projection gains, each task's torque from
// `task(X, J, equilibrium, M_inv, qd, k_p, k_eps, zeta)`, over 300 states.
template <class Controller, class TaskTorque>
double check_circle(TaskTorque task) {
  namespace robot = controllers::robots::iiwa14;
  const Vector q0 = circle_q0();
  const spatial::SE3 X0 = robot::pose_iiwa_link_ee(q0), elbow0 = robot::pose_iiwa_link_4(q0);
  auto generated = starting_at<Controller>(q0);
  const control::CircleTrajectory circle = control::CircleTrajectory::experiment2(X0.p, X0.R);
  Sampler s(2027u);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector q = s.near(q0, 0.4), qd = s.velocity();
    const double t = s.uniform(0.0, 25.0);
    const Matrix M_inv = robot::mass_matrix(q).inverse();
    const Jacobian J1 = robot::body_jacobian_iiwa_link_ee(q), J2 = robot::body_jacobian_iiwa_link_4(q);
    const spatial::SE3 X = robot::pose_iiwa_link_ee(q);
    const Vector tau1 = task(X, J1, spatial::SE3{X0.R, circle.at(t).p}, M_inv, qd, 1000.0, 0.0, 0.6);
    const Vector tau2 = task(robot::pose_iiwa_link_4(q), J2, elbow0, M_inv, qd, 500.0, 0.0, 0.6);
    const Vector tau3 = task(X, J1, X0, M_inv, qd, 0.0, 40.0, 0.6);
    const Matrix N1 = textbook_projector(J1, 0, M_inv), N2 = textbook_projector(J2, 0, M_inv);
    const Vector direct = tau1 + N1 * (tau2 + N2 * tau3) + robot::gravity_torques(q, model_gravity());
    Vector tau;
    generated.step(t, q, qd, tau);
    worst = std::max(worst, (tau - direct).norm() / direct.norm());
  }
  return worst;
}

// Eq. (3.63) with the plain task torques.
TEST(NullspaceController, CircleMatchesEq363WithTextbookProjectors) {
  const double worst = check_circle<controllers::Ch3CircleNullspace>(
      [](const spatial::SE3& X, const Jacobian& J, const spatial::SE3& e, const Matrix& M_inv, const Vector& qd,
         double k_p, double k_eps, double zeta) { return task_torque(X, J, e, M_inv, qd, k_p, k_eps, zeta); });
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_relative_torque_difference", scientific(worst));
}

// Eq. (3.63) as printed, with the hats: the orientation task's wrench scaled
// by its rotational task inertia (1 kg m^2), the others by their task mass
// (1 kg).
TEST(NullspaceController, DecoupledCircleMatchesEq363WithTextbookTaskInertias) {
  const double worst = check_circle<controllers::Ch3CircleNullspaceDecoupled>(
      [](const spatial::SE3& X, const Jacobian& J, const spatial::SE3& e, const Matrix& M_inv, const Vector& qd,
         double k_p, double k_eps, double zeta) {
        return decoupled_torque(X, J, e, M_inv, qd, k_p, k_eps, zeta, 1.0);
      });
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_relative_torque_difference", scientific(worst));
}

// The projection is not power continuous: near q0, moving slowly (so that
// the dampers' dissipation, quadratic in q', is small against the springs'
// power, linear in q'), the nullspace controller's storage sometimes grows
// faster than the robot supplies power to it, S' > -(tau - g)^T q', which no
// passive controller allows (S' = supplied - dissipated); the superposition
// controller with the same springs and dampers never does. The trajectory
// is at rest (t past its end), so that no reference power enters.
template <class Controller>
std::pair<double, int> created_power(double speed) {
  Controller c;
  Sampler s(2027u);
  double largest = -std::numeric_limits<double>::infinity();
  int states = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vector q = s.near(line_q0(), 0.3), qd = speed * s.velocity();
    Vector tau;
    typename Controller::Telemetry tm;
    c.step(100.0, q, qd, tau, &tm);
    const double excess = tm.storage_rate - tm.supplied_power;
    largest = std::max(largest, excess);
    states += excess > 1e-9 ? 1 : 0;
  }
  return {largest, states};
}

TEST(NullspaceController, ProjectionCreatesEnergyWhereSuperpositionDoesNot) {
  const auto [projected, projected_states] = created_power<controllers::Ch3LineNullspace>(0.05);
  const auto [superposed, superposed_states] = created_power<controllers::Ch3LineSuperposition>(0.05);
  EXPECT_GT(projected, 1e-3);  // measured: 0.18 W at 25 of 200 states
  EXPECT_LE(superposed, 1e-9);  // measured: at most -2e-3 W
  EXPECT_EQ(superposed_states, 0);
  RecordProperty("largest_created_power_W", scientific(projected));
  RecordProperty("states_with_created_power_of_200", std::to_string(projected_states));
}

}  // namespace
}  // namespace bondc
