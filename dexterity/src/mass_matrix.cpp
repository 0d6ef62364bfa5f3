#include "bondc/dexterity/mass_matrix.h"

#include <cstddef>

#include "bondc/dexterity/kinematics.h"
#include "bondc/spatial/adjoint.h"
#include "bondc/spatial/skew.h"

namespace bondc::dexterity {

namespace {

// The joint's motion subspace S_i in its body frame, (v, w) ordering.
spatial::Vector6 motion_subspace(const robot::Joint& joint) {
  spatial::Vector6 S = spatial::Vector6::Zero();
  if (joint.type == robot::JointType::kRevolute) {
    S.tail<3>() = joint.axis;
  } else {
    S.head<3>() = joint.axis;
  }
  return S;
}

}  // namespace

spatial::Matrix6 spatial_inertia(const robot::Inertia& inertia) {
  const double m = inertia.mass;
  const Eigen::Matrix3d C = spatial::skew(inertia.com);
  spatial::Matrix6 I;
  // Momentum (m (v + w x c), m c x v + (I_c - m C^2) w) of the body twist (v, w).
  I.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  I.topRightCorner<3, 3>() = -m * C;
  I.bottomLeftCorner<3, 3>() = m * C;
  I.bottomRightCorner<3, 3>() = inertia.inertia_com - m * C * C;
  return I;
}

const Eigen::MatrixXd& mass_matrix(const robot::RobotModel& model, Data& data,
                                   const Eigen::VectorXd& q) {
  forward_kinematics(model, data, q);
  const auto& joints = model.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    data.composite_inertia[i] = spatial_inertia(joints[i].inertia);
  }
  // Bodies are in topological order (parent < child), so walking backwards
  // completes every subtree's composite inertia before it is used.
  for (int i = model.dof() - 1; i >= 0; --i) {
    const auto u = static_cast<std::size_t>(i);
    spatial::Vector6 F = data.composite_inertia[u] * motion_subspace(joints[u]);
    data.M(i, i) = motion_subspace(joints[u]).dot(F);
    for (int j = i; joints[static_cast<std::size_t>(j)].parent >= 0;) {
      // The wrench moves to the parent frame by Ad(j_H_parent)^T.
      F = spatial::adjoint_inverse(data.parent_H_body[static_cast<std::size_t>(j)]).transpose() * F;
      j = joints[static_cast<std::size_t>(j)].parent;
      data.M(i, j) = motion_subspace(joints[static_cast<std::size_t>(j)]).dot(F);
      data.M(j, i) = data.M(i, j);
    }
    if (joints[u].parent >= 0) {
      const spatial::Matrix6 X = spatial::adjoint_inverse(data.parent_H_body[u]);
      data.composite_inertia[static_cast<std::size_t>(joints[u].parent)] +=
          X.transpose() * data.composite_inertia[u] * X;
    }
  }
  return data.M;
}

double robot_mass(const robot::RobotModel& model) {
  double m = 0.0;
  for (const robot::Joint& joint : model.joints()) {
    m += joint.inertia.mass;
  }
  return m;
}

}  // namespace bondc::dexterity
