// Every controller kernel runs without heap allocation: the allocation
// counter (tests/support) counts operator new calls around a cycle that
// uses all of them, on the iiwa, at a regular and at a singular
// configuration, and with NaN inputs (the safe-output paths).

#include <array>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "allocation_counter.h"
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
namespace {

namespace iiwa = robots::iiwa14;

volatile double g_sink = 0.0;

struct State {
  iiwa::Vector q, qd;
  spatial::SE3 target_ee, target_elbow;
};

// One cycle of experiment 2's shaping controller plus the other kernels.
// Everything it needs is on the stack or in the objects passed in.
void cycle(const State& s, HierarchicalPassivityCheck<2>& check, EnergyTank& tank, EnergyBudget<7>& budget) {
  const iiwa::Matrix M = iiwa::mass_matrix(s.q);
  const iiwa::Matrix M_inv = M.llt().solve(iiwa::Matrix::Identity());
  const Eigen::Matrix<double, 6, 7> J_ee = iiwa::body_jacobian_iiwa_link_ee(s.q);
  const Eigen::Matrix<double, 6, 7> J_el = iiwa_body_jacobian(s.q, 4);
  const spatial::SE3 H_ee = iiwa::pose_iiwa_link_ee(s.q);
  const spatial::SE3 H_el = iiwa_pose(s.q, 4);
  const Eigen::Matrix3d K1 = 1500.0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d K2 = 800.0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d K3 = 60.0 * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Z = Eigen::Matrix3d::Zero();

  ConsistentTaskHierarchy<7> h(M_inv);
  const ConsistentTask<7> t1 = h.add(J_ee, TaskRows::kTranslation);
  const ConsistentTask<7> t2 = h.add(J_el, TaskRows::kTranslation);
  const ConsistentTask<7> t3 = h.add(J_ee, TaskRows::kRotation);
  const PrincipalStiffnessScaling ctm = constrained_task_mass(
      t2.lambda_c_inv.topLeftCorner<3, 3>(), t2.lambda_inv.topLeftCorner<3, 3>(), K2, 26.334);
  const PrincipalStiffnessScaling cti = constrained_task_inertia(
      t3.lambda_c_inv.bottomRightCorner<3, 3>(), t3.lambda_inv.bottomRightCorner<3, 3>(), K3);
  const CartesianImpedance i1 = cartesian_impedance(H_ee, s.target_ee, K1, Z);
  const CartesianImpedance i2 = cartesian_impedance(H_el, s.target_elbow, check.stiffness(0), Z);
  const CartesianImpedance i3 = cartesian_impedance(H_ee, s.target_ee, Z, check.stiffness(1));
  const CartesianDamping d1 = cartesian_damping(t1.lambda_inv, K1, Z);
  const CartesianDamping d2 = cartesian_damping(t2.lambda_inv, check.stiffness(0), Z);
  const CartesianDamping d3 = cartesian_damping(t3.lambda_inv, Z, check.stiffness(1));
  iiwa::Matrix Bsu = iiwa::Matrix::Zero();
  add_task_damping<7>(Bsu, J_ee, d1.B);
  add_task_damping<7>(Bsu, J_el, d2.B);
  add_task_damping<7>(Bsu, J_ee, d3.B);
  const JointDamping<7> jd = complete_nullspace_damping<7>(Bsu, 1.2);
  const double dissipated = 0.005 * s.qd.dot(jd.B_q * s.qd);
  const PassivityCheckStep<2> ps =
      check.step({ctm.K_scaled, cti.K_scaled}, {i2.dp, i3.b_Q_e.xyz}, dissipated);
  const iiwa::Vector tau_shaping = J_ee.transpose() * i1.wrench.vector() + J_el.transpose() * i2.wrench.vector() +
                                   J_ee.transpose() * i3.wrench.vector() - jd.B_q * s.qd;

  // Nullspace projection (eq. 3.63) with decoupled torques.
  const std::array<NullspaceProjector<7>, 3> P = {nullspace_projector<7>(J_ee, M_inv, TaskRows::kTranslation),
                                                  nullspace_projector<7>(J_el, M_inv, TaskRows::kTranslation),
                                                  nullspace_projector<7>(J_ee, M_inv, TaskRows::kRotation)};
  const std::array<iiwa::Vector, 3> taus = {decoupled_task_torque<7>(J_ee, P[0], i1.wrench.vector()),
                                            decoupled_task_torque<7>(J_el, P[1], i2.wrench.vector()),
                                            task_torque<7>(J_ee, i3.wrench.vector())};
  const iiwa::Vector tau_np = successive_projection<7, 3>(taus, P);

  // Guards and the energy budget.
  const TankStep ts = tank.step(std::abs(tau_np.dot(s.qd)) * 0.005, dissipated);
  const TankStep tp = tank.try_pay(0.001, dissipated);
  const double T = 0.5 * s.qd.dot(M * s.qd);
  const EnergyBudgetStep<7> bs = budget.update(T, 0.0, i1.energy(), s.q, 0.005);
  const iiwa::Vector tau_budget = budget.torque(bs, J_ee.transpose() * i1.wrench.vector(), jd.B_q * s.qd, s.q);

  g_sink = g_sink + tau_shaping.sum() + tau_np.sum() + tau_budget.sum() + ps.budget + ts.level + tp.level +
           ctm.factors.sum() + cti.factors.sum() + static_cast<double>(t3.rank + jd.nullspace_dimension);
}

TEST(NoAllocation, ControllerKernels) {
  Random rnd(81u);
  State regular;
  regular.q = rnd.iiwa_configuration();
  regular.qd = rnd.matrix<7, 1>(0.5);
  regular.target_ee = iiwa::pose_iiwa_link_ee(regular.q + rnd.matrix<7, 1>(0.1));
  regular.target_elbow = iiwa_pose(regular.q + rnd.matrix<7, 1>(0.1), 4);
  State singular = regular;
  singular.q = iiwa::Vector::Zero();
  State nan = regular;
  nan.qd[2] = std::numeric_limits<double>::quiet_NaN();
  nan.target_ee.p.x() = std::numeric_limits<double>::infinity();

  HierarchicalPassivityCheck<2> check({SpringKind::kTranslational, SpringKind::kRotational},
                                      {Eigen::Matrix3d(800.0 * Eigen::Matrix3d::Identity()),
                                       Eigen::Matrix3d(60.0 * Eigen::Matrix3d::Identity())},
                                      0.1);
  EnergyTank tank(0.5, EnergyTankParams{0.05, 1.0, 0.0});
  EnergyBudget<7> budget(regular.q);
  const long before = testing::allocation_count();
  for (int k = 0; k < 10; ++k) {
    cycle(regular, check, tank, budget);
    cycle(singular, check, tank, budget);
    cycle(nan, check, tank, budget);
  }
  EXPECT_EQ(testing::allocation_count() - before, 0);
}

TEST(NoAllocation, CounterSeesAllocations) {
  const long before = testing::allocation_count();
  auto* p = new double(1.0);
  g_sink = g_sink + *p;
  delete p;
  EXPECT_EQ(testing::allocation_count() - before, 1);
}

}  // namespace
}  // namespace bondc::control::test

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
