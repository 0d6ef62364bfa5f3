// Task hierarchies (sec. 3.3-3.4.2): consistency of J^{ic} with every task of
// higher priority, and the constrained task masses and inertias.

#include <cstddef>
#include <random>

#include <gtest/gtest.h>

#include "bondc/dexterity/kinematics.h"
#include "bondc/dexterity/mass_matrix.h"
#include "bondc/dexterity/mobility.h"
#include "bondc/dexterity/task_hierarchy.h"
#include "files_helpers.h"
#include "test_robots.h"

namespace bondc::dexterity::test {
namespace {

// The threshold for consistency.
constexpr double kConsistency = 1e-10;

// Sec. 3.5.2: end-effector position, elbow position, end-effector orientation.
std::string iiwa_tasks_file() { return read_text("models/analysis/iiwa14.tasks"); }

class IiwaHierarchy : public ::testing::Test {
 protected:
  robot::RobotModel model_ = load("models/robots/iiwa14.urdf");
  TaskHierarchy tasks_ = *tasks_from(model_, iiwa_tasks_file()).result;
  Data data_{model_};

  Eigen::VectorXd random_configuration(std::mt19937_64& rng) {
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) {
      const robot::Joint& j = model_.joints()[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    return q;
  }
};

TEST_F(IiwaHierarchy, ConsistentJacobiansDoNotMoveHigherTasks) {
  std::mt19937_64 rng(3u);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    mass_matrix(model_, data_, random_configuration(rng));
    const std::vector<TaskResult> r = analyse_task_hierarchy(model_, data_, tasks_, robot_mass(model_));
    ASSERT_EQ(r.size(), 3u);
    const Eigen::MatrixXd M_inv = data_.M.inverse();
    for (std::size_t i = 1; i < r.size(); ++i) {
      for (std::size_t h = 0; h < i; ++h) {
        // A wrench of task h, mapped to joint accelerations by M^-1, moves no
        // consistent direction of task i.
        worst = std::max(worst, (r[i].J_c * M_inv * r[h].J.transpose()).cwiseAbs().maxCoeff());
      }
    }
  }
  EXPECT_LE(worst, kConsistency);
}

TEST_F(IiwaHierarchy, MainTaskIsUnconstrained) {
  std::mt19937_64 rng(4u);
  mass_matrix(model_, data_, random_configuration(rng));
  const std::vector<TaskResult> r = analyse_task_hierarchy(model_, data_, tasks_, robot_mass(model_));
  const robot::Frame& ee = *model_.find_frame("iiwa_link_ee");
  const Jacobian J = frame_jacobian(model_, data_, ee, ReferenceFrame::kLocalWorldAligned);
  EXPECT_EQ(r[0].J_c, J);
  EXPECT_LE(relative_difference(r[0].Lambda_c_inv, *mobility_tensor(J, data_.M)), 1e-12);
  // eq. (3.21): each CTM is the inverse eigenvalue of Lambda_p^{1c}.
  const SymmetricEigen3 e = symmetric_eigen(r[0].Lambda_p_c_inv);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(r[0].masses[static_cast<std::size_t>(j)].value * e.values[2 - j], 1.0, 1e-12);
  }
  EXPECT_EQ(r[0].rank.rank, 3);
  EXPECT_FALSE(r[0].rank.singular());
}

TEST_F(IiwaHierarchy, ConflictsFollowTheThresholds) {
  std::mt19937_64 rng(5u);
  mass_matrix(model_, data_, random_configuration(rng));
  const double m_rob = robot_mass(model_);
  const std::vector<TaskResult> r = analyse_task_hierarchy(model_, data_, tasks_, m_rob);
  for (const TaskResult& t : r) {
    for (const PrincipalValue& m : t.masses) {
      EXPECT_EQ(m.conflict, m.unbounded || m.value > tasks_.a * m_rob);  // eq. (3.22)
    }
    for (const PrincipalValue& I : t.inertias) {
      EXPECT_EQ(I.conflict, I.unbounded || I.value > tasks_.b * t.I_min);  // eq. (3.29)
    }
    // Largest mobility first: masses ascend.
    EXPECT_LE(t.masses[0].value, t.masses[1].value);
  }
}

TEST_F(IiwaHierarchy, ATaskRepeatingTheMainTaskIsInConflictEverywhere) {
  const TaskHierarchy twice = *tasks_from(model_,
                                          "task ee  frame=iiwa_link_ee parts=translation priority=1\n"
                                          "task ee2 frame=iiwa_link_ee parts=translation priority=2\n")
                                   .result;
  std::mt19937_64 rng(6u);
  mass_matrix(model_, data_, random_configuration(rng));
  const std::vector<TaskResult> r = analyse_task_hierarchy(model_, data_, twice, robot_mass(model_));
  EXPECT_EQ(r[1].rank.rank, 0);
  EXPECT_TRUE(r[1].rank.singular());
  EXPECT_EQ(r[1].rank.degenerate_directions.size(), 3u);
  for (const PrincipalValue& m : r[1].masses) {
    EXPECT_TRUE(m.unbounded);
    EXPECT_TRUE(m.conflict);
  }
}

}  // namespace
}  // namespace bondc::dexterity::test
