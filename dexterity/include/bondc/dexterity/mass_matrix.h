#pragma once
/// @file
/// The joint-space mass matrix by the composite rigid body algorithm.

#include <Eigen/Core>

#include "bondc/dexterity/data.h"
#include "bondc/robot/robot_model.h"

namespace bondc::dexterity {

/// The spatial inertia of `inertia` about its body frame's origin, in (f, m) x
/// (v, w) ordering: the map from the body twist to the body momentum.
[[nodiscard]] spatial::Matrix6 spatial_inertia(const robot::Inertia& inertia);

/// Computes M(q) into data.M by the composite rigid body algorithm
/// (Featherstone, RBDA table 6.2) and returns it. Runs forward_kinematics()
/// first. Symmetric positive definite for a valid model; entries in kg m^2,
/// kg m or kg by the joint types of the row and column.
/// Precondition: q.size() == model.dof().
const Eigen::MatrixXd& mass_matrix(const robot::RobotModel& model, Data& data,
                                   const Eigen::VectorXd& q);

/// The total mass of the moving bodies, kg: m^rob of eq. (3.22). The base
/// (URDF root link) is fixed to the world and not counted.
[[nodiscard]] double robot_mass(const robot::RobotModel& model);

}  // namespace bondc::dexterity
