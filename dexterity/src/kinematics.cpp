#include "bondc/dexterity/kinematics.h"

#include <cstddef>

#include "bondc/spatial/exp_log.h"

namespace bondc::dexterity {

namespace {

// The joint's own motion J(q): a rotation by q about the axis (Rodrigues) or a
// translation by q along it.
spatial::SE3 joint_motion(const robot::Joint& joint, double q) {
  if (joint.type == robot::JointType::kRevolute) {
    return spatial::SE3{spatial::exp_so3(joint.axis * q), Eigen::Vector3d::Zero()};
  }
  return spatial::SE3{Eigen::Matrix3d::Identity(), joint.axis * q};
}

}  // namespace

Data::Data(const robot::RobotModel& model)
    : parent_H_body(static_cast<std::size_t>(model.dof())),
      world_H_body(static_cast<std::size_t>(model.dof())),
      composite_inertia(static_cast<std::size_t>(model.dof())),
      M(Eigen::MatrixXd::Zero(model.dof(), model.dof())) {}

void forward_kinematics(const robot::RobotModel& model, Data& data, const Eigen::VectorXd& q) {
  const auto& joints = model.joints();
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const robot::Joint& joint = joints[i];
    data.parent_H_body[i] = joint.placement * joint_motion(joint, q[static_cast<Eigen::Index>(i)]);
    data.world_H_body[i] =
        joint.parent < 0
            ? data.parent_H_body[i]
            : data.world_H_body[static_cast<std::size_t>(joint.parent)] * data.parent_H_body[i];
  }
}

spatial::SE3 frame_pose(const Data& data, const robot::Frame& frame) {
  if (frame.body < 0) {
    return frame.placement;
  }
  return data.world_H_body[static_cast<std::size_t>(frame.body)] * frame.placement;
}

Jacobian frame_jacobian(const robot::RobotModel& model, const Data& data,
                        const robot::Frame& frame, ReferenceFrame reference) {
  Jacobian J = Jacobian::Zero(6, model.dof());
  const spatial::SE3 world_H_frame = frame_pose(data, frame);
  // Only the joints on the path from the frame's body to the base move it.
  for (int j = frame.body; j >= 0; j = model.joints()[static_cast<std::size_t>(j)].parent) {
    const auto u = static_cast<std::size_t>(j);
    const robot::Joint& joint = model.joints()[u];
    const Eigen::Vector3d axis = data.world_H_body[u].R * joint.axis;
    if (joint.type == robot::JointType::kRevolute) {
      J.col(j).head<3>() = axis.cross(world_H_frame.p - data.world_H_body[u].p);
      J.col(j).tail<3>() = axis;
    } else {
      J.col(j).head<3>() = axis;
    }
  }
  if (reference == ReferenceFrame::kLocal) {
    // The hybrid linear part is already the origin's velocity, so the body
    // twist is R^T times both parts (eq. 3.3 with the frame's own origin).
    J.topRows<3>() = world_H_frame.R.transpose() * J.topRows<3>();
    J.bottomRows<3>() = world_H_frame.R.transpose() * J.bottomRows<3>();
  }
  return J;
}

}  // namespace bondc::dexterity
