#include "bondc/dexterity/joint_coordinates.h"

#include <cmath>
#include <cstddef>
#include <utility>

namespace bondc::dexterity {

int ChartExpression::add(const Node& node) {
  nodes.push_back(node);
  return static_cast<int>(nodes.size()) - 1;
}

std::pair<double, double> ChartExpression::evaluate(double x) const {
  // Value and derivative of every node, in order: operands come first.
  std::vector<std::pair<double, double>> v(nodes.size());
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const Node& n = nodes[k];
    const auto a = n.lhs >= 0 ? v[static_cast<std::size_t>(n.lhs)] : std::pair<double, double>{};
    const auto b = n.rhs >= 0 ? v[static_cast<std::size_t>(n.rhs)] : std::pair<double, double>{};
    switch (n.op) {
      case Op::kNumber: v[k] = {n.value, 0.0}; break;
      case Op::kVariable: v[k] = {x, 1.0}; break;
      case Op::kNegate: v[k] = {-a.first, -a.second}; break;
      case Op::kAdd: v[k] = {a.first + b.first, a.second + b.second}; break;
      case Op::kSubtract: v[k] = {a.first - b.first, a.second - b.second}; break;
      case Op::kMultiply: v[k] = {a.first * b.first, a.second * b.first + a.first * b.second}; break;
      case Op::kDivide:
        v[k] = {a.first / b.first, (a.second * b.first - a.first * b.second) / (b.first * b.first)};
        break;
      case Op::kSin: v[k] = {std::sin(a.first), std::cos(a.first) * a.second}; break;
      case Op::kCos: v[k] = {std::cos(a.first), -std::sin(a.first) * a.second}; break;
    }
  }
  return v.back();
}

JointCoordinates::JointCoordinates(const robot::RobotModel& model) {
  for (const robot::Joint& joint : model.joints()) {
    JointChart chart;
    chart.text = variable_name(joint.type);
    const bool revolute = joint.type == robot::JointType::kRevolute;
    chart.unit = revolute ? "rad" : "m";
    chart.kind = revolute ? CoordinateKind::kAngle : CoordinateKind::kLength;
    chart.f.add({ChartExpression::Op::kVariable, 0.0, -1, -1});
    charts_.push_back(std::move(chart));
  }
}

void JointCoordinates::set_chart(int i, JointChart chart) {
  charts_[static_cast<std::size_t>(i)] = std::move(chart);
}

bool JointCoordinates::mixed_units() const {
  for (const JointChart& c : charts_) {
    if (c.unit != charts_.front().unit) {
      return true;
    }
  }
  return false;
}

ChartValues JointCoordinates::evaluate(const Eigen::VectorXd& q) const {
  const auto n = static_cast<Eigen::Index>(charts_.size());
  ChartValues out{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), -1, 0.0};
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto [p, dp_dx] = charts_[static_cast<std::size_t>(i)].f.evaluate(q[i]);
    out.p[i] = p;
    if (!(std::abs(dp_dx) >= kChartTolerance) || !std::isfinite(dp_dx) || !std::isfinite(p)) {
      if (out.singular_joint < 0) {
        out.singular_joint = static_cast<int>(i);
        out.singular_derivative = dp_dx;
      }
      continue;
    }
    out.dx_dp[i] = 1.0 / dp_dx;
  }
  return out;
}

const char* JointCoordinates::variable_name(robot::JointType type) noexcept {
  return type == robot::JointType::kRevolute ? "theta" : "d";
}

Jacobian reparametrise_jacobian(const Jacobian& J, const Eigen::VectorXd& dx_dp) {
  return J * dx_dp.asDiagonal();
}

Eigen::MatrixXd reparametrise_mass_matrix(const Eigen::MatrixXd& M, const Eigen::VectorXd& dx_dp) {
  return dx_dp.asDiagonal() * M * dx_dp.asDiagonal();
}

}  // namespace bondc::dexterity
