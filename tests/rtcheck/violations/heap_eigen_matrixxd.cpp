// A Jacobian held in a dynamic-size Eigen matrix, created in every step.
#include <Eigen/Dense>

Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) {
  Eigen::MatrixXd J(6, q.size());
  J.setZero();
  J(0, 0) = q(0);
  return J;
}

void step(const Eigen::Matrix<double, 7, 1>& q, Eigen::Matrix<double, 6, 1>& twist) {
  Eigen::VectorXd qd = q;
  twist = jacobian(qd).leftCols<1>();
}
