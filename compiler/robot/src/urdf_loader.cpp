#include "bondc/robot/urdf_loader.h"

#include <cstdint>
#include <utility>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "support/read_file.h"
#include "urdf_document.h"

namespace bondc::robot {

namespace {

// urdfdom reports parse errors through console_bridge; collect them instead of
// letting them reach stderr, so the caller gets one message as a value.
class CapturingHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) {
      first_error = text;
    }
  }
  std::string first_error;
};

class ScopedCapture {
 public:
  ScopedCapture() { console_bridge::useOutputHandler(&handler_); }
  ~ScopedCapture() { console_bridge::restorePreviousOutputHandler(); }
  ScopedCapture(const ScopedCapture&) = delete;
  ScopedCapture& operator=(const ScopedCapture&) = delete;
  [[nodiscard]] const std::string& first_error() const noexcept { return handler_.first_error; }

 private:
  CapturingHandler handler_;
};

spatial::SE3 to_se3(const urdf::Pose& pose) {
  const Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  return spatial::SE3{q.normalized().toRotationMatrix(),
                      Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z)};
}

Inertia to_inertia(const urdf::Link& link) {
  Inertia in;
  if (!link.inertial) {
    return in;
  }
  const urdf::Inertial& u = *link.inertial;
  in.mass = u.mass;
  Eigen::Matrix3d i_frame;
  i_frame << u.ixx, u.ixy, u.ixz, u.ixy, u.iyy, u.iyz, u.ixz, u.iyz, u.izz;
  // URDF: the inertia tensor is about the centre of mass, in the axes of the
  // <inertial><origin> frame, which is placed in the link frame.
  const spatial::SE3 link_H_inertial = to_se3(u.origin);
  in.com = link_H_inertial.p;
  in.inertia_com = link_H_inertial.R * i_frame * link_H_inertial.R.transpose();
  return in;
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

// No robot description is near this; the bound keeps a wrong path (a log,
// an image) from filling the memory.
constexpr std::uintmax_t kMaxUrdfBytes = std::uintmax_t{64} << 20;

constexpr const char* kSupported = "bondc supports revolute, continuous, prismatic and fixed joints";

UrdfLoadResult failure(const std::string& file, const detail::UrdfProblem& p) {
  UrdfLoadResult r;
  r.line = p.line;
  r.column = p.column;
  r.error = file + (p.line > 0 ? ":" + std::to_string(p.line) + ":" + std::to_string(p.column) : "") +
            ": error: " + p.message;
  return r;
}

}  // namespace

class UrdfLoader {
 public:
  UrdfLoader(std::string display_name, const urdf::ModelInterface& urdf, const detail::UrdfDocument& document)
      : file_(std::move(display_name)), urdf_(urdf), document_(document) {}

  UrdfLoadResult run() {
    model_.name_ = urdf_.getName();
    model_.source_ = file_;
    const urdf::LinkConstSharedPtr root = urdf_.getRoot();
    model_.base_link_ = root->name;
    model_.frames_.push_back(Frame{root->name, -1, spatial::SE3{}, true, root->name, spatial::SE3{}});
    // The base is fixed to the world, so its inertia (and that of links fixed
    // to it) does not enter the dynamics; a URDF that gives it a non-physical
    // one is still wrong.
    if (!check_inertia(*root) || !visit_children(*root, -1, spatial::SE3{})) return failure(file_, error_);
    return UrdfLoadResult{std::move(model_), {}};
  }

 private:
  // The values urdfdom parsed, which the model uses, are those checked.
  bool check_inertia(const urdf::Link& link) {
    const std::string problem = to_inertia(link).physical_problem();
    if (problem.empty()) return true;
    error_ = document_.at_inertial(link.name, "link '" + link.name + "' has " + problem);
    return false;
  }

  // Adds the subtree below `link`, which is rigidly attached to body `body`
  // with body_H_link = `body_H_link`.
  bool visit_children(const urdf::Link& link, int body, const spatial::SE3& body_H_link) {
    for (const urdf::JointSharedPtr& joint : link.child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(joint->child_link_name);
      if (!check_inertia(*child)) return false;
      const spatial::SE3 body_H_child = body_H_link * to_se3(joint->parent_to_joint_origin_transform);
      if (joint->type == urdf::Joint::FIXED) {
        // Merge: the child's inertia joins the body, its frame becomes a frame
        // of the body, and its subtree hangs off the body.
        if (body >= 0) {
          model_.joints_[static_cast<std::size_t>(body)].inertia.add(
              to_inertia(*child).transformed(body_H_child));
        }
        model_.frames_.push_back(Frame{child->name, body, body_H_child, true, child->name, spatial::SE3{}});
        if (!visit_children(*child, body, body_H_child)) {
          return false;
        }
        continue;
      }
      if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
          joint->type != urdf::Joint::PRISMATIC) {
        error_.message = "joint '" + joint->name + "' has type '" + type_name(joint->type) + "'; " + kSupported;
        return false;
      }
      if (joint->mimic) {
        // A mimic joint is a constraint between coordinates; treating it as
        // independent would silently change the robot.
        error_.message = "joint '" + joint->name + "' mimics joint '" + joint->mimic->joint_name +
                         "'; bondc does not support mimic joints";
        return false;
      }
      Joint j;
      j.name = joint->name;
      j.link = child->name;
      j.type = joint->type == urdf::Joint::PRISMATIC ? JointType::kPrismatic : JointType::kRevolute;
      j.parent = body;
      j.placement = body_H_child;
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.norm() > 1e-12)) {
        error_.message = "joint '" + joint->name + "' has a zero axis; give <axis xyz> a non-zero direction";
        return false;
      }
      j.axis = axis.normalized();
      if (joint->limits) {
        j.velocity_limit = joint->limits->velocity;
        j.effort_limit = joint->limits->effort;
        if (joint->type != urdf::Joint::CONTINUOUS) {
          j.has_position_limits = true;
          j.lower = joint->limits->lower;
          j.upper = joint->limits->upper;
        }
      }
      if (joint->dynamics) {
        j.damping = joint->dynamics->damping;
        j.friction = joint->dynamics->friction;
      }
      j.inertia = to_inertia(*child);
      model_.joints_.push_back(std::move(j));
      const int index = static_cast<int>(model_.joints_.size()) - 1;
      model_.frames_.push_back(Frame{child->name, index, spatial::SE3{}, true, child->name, spatial::SE3{}});
      if (!visit_children(*child, index, spatial::SE3{})) {
        return false;
      }
    }
    return true;
  }

  std::string file_;
  const urdf::ModelInterface& urdf_;
  const detail::UrdfDocument& document_;
  RobotModel model_;
  detail::UrdfProblem error_;
};

UrdfLoadResult load_urdf_string(const std::string& xml, const std::string& display_name) {
  const detail::UrdfDocument document(xml);
  if (document.problem()) return failure(display_name, *document.problem());
  urdf::ModelInterfaceSharedPtr urdf;
  std::string parser_error;
  {
    const ScopedCapture capture;
    urdf = urdf::parseURDF(xml);
    parser_error = capture.first_error();
  }
  if (!urdf) {
    if (parser_error.empty()) {
      parser_error = "not a valid URDF document";
    }
    return failure(display_name, {"malformed URDF: " + parser_error});
  }
  return UrdfLoader(display_name, *urdf, document).run();
}

UrdfLoadResult load_urdf(const std::string& path) {
  FileText read = read_regular_file(path, kMaxUrdfBytes);
  if (!read.text) return failure(path, {"cannot read the URDF file: " + read.error});
  return load_urdf_string(*read.text, path);
}

}  // namespace bondc::robot
