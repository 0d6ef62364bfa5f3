#include "bondc/dexterity/task_hierarchy.h"

#include <cstddef>

#include <Eigen/Cholesky>

#include "bondc/dexterity/kinematics.h"
#include "bondc/dexterity/mobility.h"

namespace bondc::dexterity {

namespace {

// Principal values of a consistent 3x3 block, largest mobility (smallest
// mass) first: value_j = 1/lambda_j (eqs. 3.21, 3.28). A direction is
// unbounded when its mobility is below `tolerance` times the largest mobility
// of `unconstrained`, the same block without the tasks above.
std::array<PrincipalValue, 3> principal_values(const Eigen::Matrix3d& block,
                                               const Eigen::Matrix3d& unconstrained,
                                               double tolerance) {
  const SymmetricEigen3 e = symmetric_eigen(block);
  const double largest = symmetric_eigen(unconstrained).values[2];
  std::array<PrincipalValue, 3> out;
  for (int k = 0; k < 3; ++k) {
    PrincipalValue& v = out[static_cast<std::size_t>(k)];
    v.direction = e.vectors.col(2 - k);
    const double mobility = e.values[2 - k];
    v.unbounded = !(mobility > tolerance * largest);
    v.value = v.unbounded ? 0.0 : 1.0 / mobility;
  }
  return out;
}

}  // namespace

Eigen::MatrixXd task_rows(const Jacobian& J, TaskParts parts) {
  switch (parts) {
    case TaskParts::kTranslation: return J.topRows<3>();
    case TaskParts::kRotation: return J.bottomRows<3>();
    case TaskParts::kBoth: break;
  }
  return J;
}

std::vector<TaskResult> analyse_task_hierarchy(const robot::RobotModel& model, const Data& data,
                                               const TaskHierarchy& hierarchy, double robot_mass,
                                               double tolerance) {
  const Eigen::Index n = model.dof();
  const Eigen::LLT<Eigen::MatrixXd> M(data.M);
  const Eigen::MatrixXd M_inv = M.solve(Eigen::MatrixXd::Identity(n, n));
  // (N^1 N^2 ... N^{i-1})^T, the motion-side product of eq. (3.44).
  Eigen::MatrixXd N_product_T = Eigen::MatrixXd::Identity(n, n);
  std::vector<TaskResult> results;
  for (const Task& task : hierarchy.tasks) {
    const robot::Frame& frame = model.frames()[static_cast<std::size_t>(task.frame)];
    const Jacobian J_full = frame_jacobian(model, data, frame, ReferenceFrame::kLocalWorldAligned);
    TaskResult r;
    r.J = task_rows(J_full, task.parts);
    r.J_c = J_full * N_product_T;                                 // eq. (3.44)
    r.Lambda_c_inv = r.J_c * M_inv * r.J_c.transpose();           // eq. (3.45)
    r.Lambda_c_inv = 0.5 * (r.Lambda_c_inv + r.Lambda_c_inv.transpose()).eval();
    r.Lambda_p_c_inv = translational_block(r.Lambda_c_inv);
    r.Lambda_eps_c_inv = rotational_block(r.Lambda_c_inv);
    const spatial::Matrix6 Lambda_inv = J_full * M_inv * J_full.transpose();
    r.masses = principal_values(r.Lambda_p_c_inv, translational_block(Lambda_inv), tolerance);
    r.inertias = principal_values(r.Lambda_eps_c_inv, rotational_block(Lambda_inv), tolerance);
    for (PrincipalValue& m : r.masses) {
      m.conflict = m.unbounded || m.value > hierarchy.a * robot_mass;  // eq. (3.22)
    }
    r.I_min = r.inertias[0].value;  // largest mobility, unless unbounded
    for (PrincipalValue& I : r.inertias) {
      I.conflict = I.unbounded || I.value > hierarchy.b * r.I_min;  // eq. (3.29)
    }
    // The task's own rows: its rank, and its nullspace for the tasks below.
    const Eigen::MatrixXd J_c_rows = task_rows(r.J_c, task.parts);
    const Eigen::MatrixXd Lambda_rows_inv = J_c_rows * M_inv * J_c_rows.transpose();
    const Eigen::VectorXd unconstrained = (r.J * M_inv * r.J.transpose()).diagonal();
    r.rank = analyse_rank(Lambda_rows_inv, unconstrained, static_cast<int>(n), tolerance);
    // N^T = I - Jbar J^{ic} with Jbar = M^-1 J^{icT} Lambda^{ic} (eqs. 3.13, 3.15).
    const Eigen::MatrixXd J_bar =
        M_inv * J_c_rows.transpose() * generalised_inverse(Lambda_rows_inv, unconstrained, tolerance);
    N_product_T = (Eigen::MatrixXd::Identity(n, n) - J_bar * J_c_rows) * N_product_T;
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace bondc::dexterity
