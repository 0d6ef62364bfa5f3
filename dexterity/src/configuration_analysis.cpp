#include "bondc/dexterity/configuration_analysis.h"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <vector>

#include <Eigen/Eigenvalues>

#include "bondc/dexterity/kinematics.h"
#include "bondc/dexterity/mass_matrix.h"

namespace bondc::dexterity {

namespace {

// The joint motion that moves nothing: the eigenvector of M's smallest
// eigenvalue. The loader accepts only physical link inertias (positive
// semi-definite), so M is singular only where a motion moves no mass and no
// rotational inertia.
std::string massless_motion(const robot::RobotModel& model, const Eigen::MatrixXd& M) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(M);
  Eigen::VectorXd v = eigen.eigenvectors().col(0);
  v /= v.cwiseAbs().maxCoeff();
  std::ostringstream s;
  std::vector<std::size_t> moving;
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::abs(v[i]) > 1e-6) moving.push_back(static_cast<std::size_t>(i));
  if (moving.size() == 1) {
    s << "joint '" << model.joints()[moving.front()].name << "'";
  } else {
    s << "the joint velocities in the ratio";
    for (std::size_t i : moving) s << (i == moving.front() ? " " : ", ") << model.joints()[i].name << ": " << v[Eigen::Index(i)];
  }
  s << (moving.size() == 1 ? " moves" : " move") << " no mass and no rotational inertia (smallest eigenvalue of M: "
    << eigen.eigenvalues()[0] << ")";
  return s.str();
}

}  // namespace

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
    out.error = "the mass matrix of robot '" + model.name() + "' is not positive definite here: " +
                massless_motion(model, a.M);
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
