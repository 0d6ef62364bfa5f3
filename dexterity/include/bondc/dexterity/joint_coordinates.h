#pragma once
/// @file
/// Joint coordinates other than the URDF's: per joint a chart p = f(x) of the
/// URDF coordinate x (theta in rad for revolute joints, d in m for prismatic
/// ones), and the chain rule that carries J and M into the new coordinates
/// (appendix A.2: set 1 in rad, set 2 with p_i = l_i sin(theta_i) in m, set 3
/// mixed). Lambda^-1 = J M^-1 J^T comes out the same in every set; J J^T does
/// not (sec. 2.2.2).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "bondc/dexterity/data.h"
#include "bondc/robot/robot_model.h"
#include "support/source_manager.h"

namespace bondc::dexterity {

/// An expression p = f(x) over one variable, kept as nodes in evaluation
/// order (operands before the node that uses them; the last node is the
/// result).
struct ChartExpression {
  /// Node operations.
  enum class Op { kNumber, kVariable, kNegate, kAdd, kSubtract, kMultiply, kDivide, kSin, kCos };
  /// One node: a number, the variable, or an operation on earlier nodes.
  struct Node {
    /// What the node computes.
    Op op = Op::kVariable;
    /// The number of a kNumber node.
    double value = 0.0;
    /// Index of the (first) operand.
    int lhs = -1;
    /// Index of the second operand of a binary operation.
    int rhs = -1;
  };
  /// Nodes; the last one is the result.
  std::vector<Node> nodes;

  /// Appends a node and returns its index.
  int add(const Node& node);
  /// f(x) and df/dx (forward-mode differentiation).
  [[nodiscard]] std::pair<double, double> evaluate(double x) const;
};

/// What a coordinate measures, for deciding whether J J^T mixes units.
enum class CoordinateKind { kAngle, kLength };

/// The coordinate chart of one joint.
struct JointChart {
  /// The expression as written (e.g. "1.0 * sin(theta)"), or the variable.
  std::string text;
  /// Unit of p: rad, deg, m, cm or mm.
  std::string unit;
  /// Angle (rad, deg) or length (m, cm, mm).
  CoordinateKind kind = CoordinateKind::kAngle;
  /// p = f(x).
  ChartExpression f;
  /// Where the expression was written; invalid for the URDF chart.
  SourceRange where;
};

/// The chart of every joint at one configuration.
struct ChartValues {
  /// The configuration in the charts' coordinates.
  Eigen::VectorXd p;
  /// dx/dp per joint (the diagonal of the chain-rule matrix).
  Eigen::VectorXd dx_dp;
  /// The first joint whose chart is singular here (|dp/dx| below
  /// kChartTolerance or not finite), or -1.
  int singular_joint = -1;
  /// dp/dx of that joint.
  double singular_derivative = 0.0;
};

/// |dp/dx| below this (file units per rad or per m) makes a chart singular:
/// the coordinate no longer distinguishes nearby configurations.
inline constexpr double kChartTolerance = 1e-9;

/// One chart per joint.
class JointCoordinates {
 public:
  /// The URDF coordinates: theta [rad] for revolute joints, d [m] for
  /// prismatic ones (set 1 of appendix A.2 for a revolute robot).
  explicit JointCoordinates(const robot::RobotModel& model);

  /// The charts, in joint order.
  [[nodiscard]] const std::vector<JointChart>& charts() const noexcept { return charts_; }
  /// Replaces the chart of joint `i`.
  void set_chart(int i, JointChart chart);
  /// True when the coordinates do not all carry one unit: J J^T then adds
  /// entries of different units and its eigenvalues have no meaning.
  [[nodiscard]] bool mixed_units() const;
  /// Evaluates every chart at `q` (URDF coordinates).
  [[nodiscard]] ChartValues evaluate(const Eigen::VectorXd& q) const;

  /// The variable name of a joint's URDF coordinate: "theta" or "d".
  [[nodiscard]] static const char* variable_name(robot::JointType type) noexcept;

 private:
  std::vector<JointChart> charts_;
};

/// J_p = J_x dx/dp (chain rule, appendix A.2), with dx/dp diagonal.
[[nodiscard]] Jacobian reparametrise_jacobian(const Jacobian& J, const Eigen::VectorXd& dx_dp);

/// M_p = (dx/dp)^T M_x dx/dp: kinetic co-energy (eq. 2.14) is the same in
/// every chart.
[[nodiscard]] Eigen::MatrixXd reparametrise_mass_matrix(const Eigen::MatrixXd& M,
                                                        const Eigen::VectorXd& dx_dp);

}  // namespace bondc::dexterity
