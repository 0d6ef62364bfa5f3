#pragma once
// The controllers of experiment 2 (sec. 3.5.2: flange translation, elbow
// translation, flange rotation) on the iiwa, written with the controller
// kernels: impedance shaping with the hierarchical check (eq. 3.64),
// nullspace projection with decoupled torques (eq. 3.63), and the energy
// budget of sec. 4.3 with a tank. Shared by the zero-allocation test and the
// benchmark (bench/control); not a controller the project ships (issue 5's
// generated controllers are).

#include <array>
#include <cmath>

#include <Eigen/Cholesky>

#include "bondc/control/cartesian_damping.h"
#include "bondc/control/cartesian_impedance.h"
#include "bondc/control/consistent_task_hierarchy.h"
#include "bondc/control/constrained_task_inertia.h"
#include "bondc/control/constrained_task_mass.h"
#include "bondc/control/energy_budget.h"
#include "bondc/control/energy_tank.h"
#include "bondc/control/hierarchical_passivity_check.h"
#include "bondc/control/joint_damping.h"
#include "bondc/control/nullspace_projection.h"
#include "random_inputs.h"

namespace bondc::control::test {

namespace exp2 {
using Vector = robots::iiwa14::Vector;
using Matrix = robots::iiwa14::Matrix;
using Jacobian = Eigen::Matrix<double, 6, 7>;
// Table F.2 (superposition and shaping).
inline const Eigen::Matrix3d kK1 = 1500.0 * Eigen::Matrix3d::Identity();
inline const Eigen::Matrix3d kK2 = 800.0 * Eigen::Matrix3d::Identity();
inline const Eigen::Matrix3d kK3 = 60.0 * Eigen::Matrix3d::Identity();
inline const Eigen::Matrix3d kZero = Eigen::Matrix3d::Zero();
inline constexpr double kPeriod = 0.005;
inline constexpr double kRobotMass = 26.334;
}  // namespace exp2

/// Robot state and the two equilibria.
struct State {
  exp2::Vector q, qd;
  spatial::SE3 target_ee, target_elbow;
};

/// What the controllers need from the robot model, once per cycle.
struct Kinematics {
  exp2::Matrix M, M_inv;
  exp2::Jacobian J_ee, J_el;
  spatial::SE3 H_ee, H_el;
};

inline Kinematics kinematics(const State& s) {
  Kinematics k;
  k.M = robots::iiwa14::mass_matrix(s.q);
  // rtcheck: allow(heap, exception) reason: a 7x7 LLT keeps its temporaries on the stack (runtime_control_no_allocation_test); the generated controllers will take M^-1 from the model
  k.M_inv = k.M.llt().solve(exp2::Matrix::Identity());
  k.J_ee = robots::iiwa14::body_jacobian_iiwa_link_ee(s.q);
  k.J_el = iiwa_body_jacobian(s.q, 4);
  k.H_ee = robots::iiwa14::pose_iiwa_link_ee(s.q);
  k.H_el = iiwa_pose(s.q, 4);
  return k;
}

/// Eq. (3.64): tau' = tau^1 + tau^2' + tau^3' - B_q' qd, stiffnesses of
/// tasks 2 and 3 scaled (secs. 3.4.1-3.4.2) and admitted by the check
/// (subsystem 0: task 2 translation, 1: task 3 rotation).
inline exp2::Vector shaping_torque(const State& s, const Kinematics& k, HierarchicalPassivityCheck<2>& check,
                                   double& dissipated) {
  ConsistentTaskHierarchy<7> h(k.M_inv);
  const ConsistentTask<7> t1 = h.add(k.J_ee, TaskRows::kTranslation);
  const ConsistentTask<7> t2 = h.add(k.J_el, TaskRows::kTranslation);
  const ConsistentTask<7> t3 = h.add(k.J_ee, TaskRows::kRotation);
  const PrincipalStiffnessScaling ctm = constrained_task_mass(
      t2.lambda_c_inv.topLeftCorner<3, 3>(), t2.lambda_inv.topLeftCorner<3, 3>(), exp2::kK2, exp2::kRobotMass);
  const PrincipalStiffnessScaling cti = constrained_task_inertia(
      t3.lambda_c_inv.bottomRightCorner<3, 3>(), t3.lambda_inv.bottomRightCorner<3, 3>(), exp2::kK3);
  const SpringDisplacement x2 = spring_displacement(k.H_el, s.target_elbow);
  const SpringDisplacement x3 = spring_displacement(k.H_ee, s.target_ee);
  const PassivityCheckStep<2> ps = check.step({ctm.K_scaled, cti.K_scaled}, {x2.dp, x3.b_Q_e.xyz}, dissipated);
  const CartesianImpedance i1 = cartesian_impedance(k.H_ee, s.target_ee, exp2::kK1, exp2::kZero);
  const CartesianImpedance i2 = cartesian_impedance(k.H_el, s.target_elbow, check.stiffness(0), exp2::kZero);
  const CartesianImpedance i3 = cartesian_impedance(k.H_ee, s.target_ee, exp2::kZero, check.stiffness(1));
  const CartesianDamping d1 = cartesian_damping(t1.lambda_inv, exp2::kK1, exp2::kZero);
  const CartesianDamping d2 = cartesian_damping(t2.lambda_inv, check.stiffness(0), exp2::kZero);
  const CartesianDamping d3 = cartesian_damping(t3.lambda_inv, exp2::kZero, check.stiffness(1));
  exp2::Matrix Bsu = exp2::Matrix::Zero();
  add_task_damping<7>(Bsu, k.J_ee, d1.B);
  add_task_damping<7>(Bsu, k.J_el, d2.B);
  add_task_damping<7>(Bsu, k.J_ee, d3.B);
  const JointDamping<7> jd = complete_nullspace_damping<7>(Bsu, 1.2);
  dissipated = exp2::kPeriod * s.qd.dot(jd.B_q * s.qd);  // for the next cycle's check
  (void)ps;
  return k.J_ee.transpose() * (i1.wrench.vector() + i3.wrench.vector()) + k.J_el.transpose() * i2.wrench.vector() -
         jd.B_q * s.qd;
}

/// Eq. (3.63) with decoupled torques for tasks 1 and 2 and Cartesian
/// dampers B = 2 zeta sqrt(k) sqrt(Lambda) on each task.
inline exp2::Vector nullspace_torque(const State& s, const Kinematics& k) {
  const std::array<NullspaceProjector<7>, 3> P = {nullspace_projector<7>(k.J_ee, k.M_inv, TaskRows::kTranslation),
                                                  nullspace_projector<7>(k.J_el, k.M_inv, TaskRows::kTranslation),
                                                  nullspace_projector<7>(k.J_ee, k.M_inv, TaskRows::kRotation)};
  const CartesianImpedance i1 = cartesian_impedance(k.H_ee, s.target_ee, exp2::kK1, exp2::kZero);
  const CartesianImpedance i2 = cartesian_impedance(k.H_el, s.target_elbow, exp2::kK2, exp2::kZero);
  const CartesianImpedance i3 = cartesian_impedance(k.H_ee, s.target_ee, exp2::kZero, exp2::kK3);
  const CartesianDamping d1 = cartesian_damping(k.J_ee * k.M_inv * k.J_ee.transpose(), exp2::kK1, exp2::kZero);
  const CartesianDamping d2 = cartesian_damping(k.J_el * k.M_inv * k.J_el.transpose(), exp2::kK2, exp2::kZero);
  const CartesianDamping d3 = cartesian_damping(k.J_ee * k.M_inv * k.J_ee.transpose(), exp2::kZero, exp2::kK3);
  const Eigen::Matrix<double, 6, 1> xi_ee = k.J_ee * s.qd;
  const Eigen::Matrix<double, 6, 1> xi_el = k.J_el * s.qd;
  const std::array<exp2::Vector, 3> taus = {
      decoupled_task_torque<7>(k.J_ee, P[0], i1.wrench.vector() - d1.B * xi_ee),
      decoupled_task_torque<7>(k.J_el, P[1], i2.wrench.vector() - d2.B * xi_el),
      decoupled_task_torque<7>(k.J_ee, P[2], i3.wrench.vector() - d3.B * xi_ee)};
  return successive_projection<7, 3>(taus, P);
}

/// The energy budget of sec. 4.3 on the flange task, with a tank guarding
/// a demand.
inline exp2::Vector budget_torque(const State& s, const Kinematics& k, EnergyTank& tank, EnergyBudget<7>& budget) {
  const CartesianImpedance i1 = cartesian_impedance(k.H_ee, s.target_ee, exp2::kK1, exp2::kZero);
  const double T = 0.5 * s.qd.dot(k.M * s.qd);
  const EnergyBudgetStep<7> bs = budget.update(T, 0.0, i1.energy(), s.q, exp2::kPeriod);
  const exp2::Vector tau_damping = 0.5 * s.qd;
  const TankStep ts = tank.step(exp2::kPeriod * std::abs(tau_damping.dot(s.qd)), exp2::kPeriod * s.qd.squaredNorm());
  return budget.torque(bs, k.J_ee.transpose() * i1.wrench.vector(), tau_damping, s.q) * ts.fraction;
}

}  // namespace bondc::control::test
