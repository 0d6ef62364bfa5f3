// Consistent Jacobians and mobility tensors (eqs. 3.18-3.20, 3.43-3.45)
// against eqs. (3.18)-(3.20) written out for two tasks, and the consistency
// J^{ic} M^-1 J^{kT} = 0 (k < i) for three, on the iiwa.

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "bondc/control/consistent_task_hierarchy.h"
#include "bondc/control/nullspace_projection.h"
#include "measured.h"
#include "random_inputs.h"
#include "textbook.h"

namespace bondc::control::test {
namespace {

namespace iiwa = robots::iiwa14;
using Jac = Eigen::Matrix<double, 6, iiwa::kDof>;

TEST(ConsistentTaskHierarchy, TwoTasksAreEquations318To320) {
  Random rnd(41u);
  double worst_J = 0.0, worst_L = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const iiwa::Matrix M_inv = iiwa_mass_matrix_inverse(q);
    const Jac J1 = iiwa::body_jacobian_iiwa_link_ee(q);
    const Jac J2 = iiwa_body_jacobian(q, 4);
    ConsistentTaskHierarchy<7> h(M_inv);
    const ConsistentTask<7> t1 = h.add(J1, TaskRows::kTranslation);
    const ConsistentTask<7> t2 = h.add(J2, TaskRows::kTranslation);
    EXPECT_LT((t1.J_c - J1).norm(), 1e-15 * J1.norm());
    const Eigen::MatrixXd N1 = textbook_projector(J1.topRows<3>(), M_inv);
    const Eigen::MatrixXd J2c = Eigen::MatrixXd(J2) * N1.transpose();  // eq. (3.19)
    const Eigen::MatrixXd L2c = J2c * M_inv * J2c.transpose();        // eq. (3.20)
    worst_J = std::max(worst_J, (t2.J_c - J2c).norm() / J2.norm());
    worst_L = std::max(worst_L, (t2.lambda_c_inv - L2c).norm() / t2.lambda_inv.norm());
    // The torque-side product after task 1 is N^1 (eq. 3.18: J^{2cT} = N^1 J^{2T}).
    // (Checked through J_c above; the projector itself:)
    const ConsistentTaskHierarchy<7> h1 = [&] {
      ConsistentTaskHierarchy<7> g(M_inv);
      (void)g.add(J1, TaskRows::kTranslation);
      return g;
    }();
    EXPECT_LT((h1.torque_projector() - N1).norm(), 1e-8 * N1.norm());
  }
  EXPECT_LT(worst_J, 1e-9);
  EXPECT_LT(worst_L, 1e-9);
  record("worst_relative_Jc_error", worst_J);
  record("worst_relative_Lambda_c_error", worst_L);
}

// Experiment 2's hierarchy: flange translation, elbow translation, flange
// rotation. Every consistent task is dynamically consistent with every task
// above it, and its torque J^{icT} F accelerates none of them.
TEST(ConsistentTaskHierarchy, ThreeTasksAreConsistentWithEveryTaskAbove) {
  Random rnd(42u);
  double worst = 0.0;
  int printed_inconsistent = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const iiwa::Vector q = rnd.iiwa_configuration();
    const iiwa::Matrix M_inv = iiwa_mass_matrix_inverse(q);
    const Jac Jee = iiwa::body_jacobian_iiwa_link_ee(q);
    const Jac J1 = task_rows<7>(Jee, TaskRows::kTranslation);
    const Jac J2 = task_rows<7>(iiwa_body_jacobian(q, 4), TaskRows::kTranslation);
    const Jac J3 = task_rows<7>(Jee, TaskRows::kRotation);
    ConsistentTaskHierarchy<7> h(M_inv);
    const ConsistentTask<7> t1 = h.add(J1, TaskRows::kTranslation);
    const ConsistentTask<7> t2 = h.add(J2, TaskRows::kTranslation);
    const iiwa::Matrix P3 = h.torque_projector();
    const ConsistentTask<7> t3 = h.add(J3, TaskRows::kRotation);
    const double scale = J3.norm() * (M_inv * J1.transpose()).norm();
    const Jac J3c = task_rows<7>(t3.J_c, TaskRows::kRotation);
    worst = std::max(worst, (J3c * M_inv * J1.transpose()).norm() / scale);
    worst = std::max(worst, (J3c * M_inv * J2.transpose()).norm() / scale);
    worst = std::max(worst, (task_rows<7>(t2.J_c, TaskRows::kTranslation) * M_inv * J1.transpose()).norm() / scale);
    // tau^{3c} = P J^{3T} F = J^{3cT} F (eq. 3.43) accelerates neither task above.
    const Eigen::Matrix<double, 6, 1> F = rnd.matrix<6, 1>(10.0);
    const iiwa::Vector tau3 = P3 * J3.transpose() * F;
    EXPECT_LT((tau3 - J3c.transpose() * F).norm(), 1e-9 * tau3.norm() + 1e-12);
    EXPECT_LT((J1 * M_inv * tau3).norm(), 1e-9 * (J1 * M_inv).norm() * tau3.norm() + 1e-12);
    EXPECT_LT((J2 * M_inv * tau3).norm(), 1e-9 * (J2 * M_inv).norm() * tau3.norm() + 1e-12);
    (void)t1;
    // Eq. (3.44) as printed, with projectors of the plain J^1 and J^2.
    const NullspaceProjector<7> N1 = nullspace_projector<7>(J1, M_inv, TaskRows::kTranslation);
    const NullspaceProjector<7> N2 = nullspace_projector<7>(J2, M_inv, TaskRows::kTranslation);
    const Jac J3c_printed = J3 * (N1.N_tau * N2.N_tau).transpose();
    if ((J3c_printed * M_inv * J2.transpose()).norm() > 1e-6 * scale) {
      ++printed_inconsistent;
    }
  }
  EXPECT_LT(worst, 1e-9);
  record("worst_consistency_residual", worst);
  // The finding recorded in docs/design.md: with the printed product the
  // third task still accelerates the second almost everywhere.
  EXPECT_GT(printed_inconsistent, 150);
  record("printed_eq_3_44_inconsistent_of_200", printed_inconsistent);
}

TEST(ConsistentTaskHierarchy, ConflictIsFlaggedAsSingular) {
  // Flange with all six rows, then the elbow's translation: six joints' worth
  // of task above leave the 7-joint iiwa one consistent elbow direction.
  Random rnd(43u);
  const iiwa::Vector q = rnd.iiwa_configuration();
  ConsistentTaskHierarchy<7> h(iiwa_mass_matrix_inverse(q));
  const ConsistentTask<7> t1 = h.add(iiwa::body_jacobian_iiwa_link_ee(q), TaskRows::kBoth);
  EXPECT_EQ(t1.rank, 6);
  EXPECT_TRUE(t1.flags.none());
  const ConsistentTask<7> t2 = h.add(iiwa_body_jacobian(q, 4), TaskRows::kTranslation);
  EXPECT_EQ(t2.rank, 1);
  EXPECT_TRUE(t2.flags.has(Flag::kSingular));
}

TEST(ConsistentTaskHierarchy, NonFiniteInputIsNotAdded) {
  Random rnd(44u);
  const iiwa::Vector q = rnd.iiwa_configuration();
  ConsistentTaskHierarchy<7> h(iiwa_mass_matrix_inverse(q));
  Jac bad = iiwa::body_jacobian_iiwa_link_ee(q);
  bad(1, 1) = std::nan("");
  const ConsistentTask<7> t = h.add(bad, TaskRows::kBoth);
  EXPECT_TRUE(t.flags.has(Flag::kNonFiniteInput));
  EXPECT_EQ(t.J_c, Jac::Zero());
  EXPECT_EQ(h.torque_projector(), iiwa::Matrix::Identity());
}

}  // namespace
}  // namespace bondc::control::test
