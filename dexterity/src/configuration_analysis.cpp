#include "bondc/dexterity/configuration_analysis.h"

#include <cstddef>
#include <sstream>

#include "bondc/dexterity/kinematics.h"
#include "bondc/dexterity/mass_matrix.h"

namespace bondc::dexterity {

AnalysisOutcome analyse_configuration(const robot::RobotModel& model, Data& data,
                                      const robot::Frame& frame, const JointCoordinates& coordinates,
                                      const Eigen::VectorXd& q, const AnalysisOptions& options) {
  AnalysisOutcome out;
  ConfigurationAnalysis a;
  a.q = q;
  a.coordinates = coordinates.evaluate(q);
  if (a.coordinates.singular_joint >= 0) {
    const auto j = static_cast<std::size_t>(a.coordinates.singular_joint);
    const JointChart& chart = coordinates.charts()[j];
    std::ostringstream s;
    s << "the coordinate '" << chart.text << "' of joint '" << model.joints()[j].name
      << "' is singular at " << JointCoordinates::variable_name(model.joints()[j].type) << " = "
      << q[static_cast<Eigen::Index>(j)] << " (dp/d" << JointCoordinates::variable_name(model.joints()[j].type)
      << " = " << a.coordinates.singular_derivative << "): it cannot express J and M here";
    out.error = s.str();
    out.where = chart.where;
    return out;
  }
  mass_matrix(model, data, q);
  a.world_H_frame = frame_pose(data, frame);
  const Eigen::VectorXd& D = a.coordinates.dx_dp;
  a.J_hybrid = reparametrise_jacobian(
      frame_jacobian(model, data, frame, ReferenceFrame::kLocalWorldAligned), D);
  a.J_body = reparametrise_jacobian(frame_jacobian(model, data, frame, ReferenceFrame::kLocal), D);
  a.M = reparametrise_mass_matrix(data.M, D);
  a.JJt = a.J_hybrid * a.J_hybrid.transpose();
  std::optional<Mobility> mobility = analyse_mobility(a.J_hybrid, a.M, options.tolerance);
  if (!mobility) {
    out.error = "the mass matrix of robot '" + model.name() +
                "' is not positive definite here: a joint moves no mass or inertia";
    return out;
  }
  a.mobility = *mobility;
  if (options.direction) {
    a.m_u = reflected_mass(a.mobility.Lambda_p_inv, *options.direction, options.tolerance);
  }
  if (options.hierarchy != nullptr) {
    a.tasks = analyse_task_hierarchy(model, data, *options.hierarchy, robot_mass(model),
                                     options.tolerance);
  }
  out.analysis = std::move(a);
  return out;
}

}  // namespace bondc::dexterity
