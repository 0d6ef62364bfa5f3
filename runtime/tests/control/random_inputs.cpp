// Random::spd() of random_inputs.h, instantiated for the sizes the tests
// use, and the iiwa's M^-1 (by textbook.h's LU).

#include "random_inputs.h"

#include <Eigen/QR>

#include "textbook.h"

namespace bondc::control::test {

template <int D>
Eigen::Matrix<double, D, D> Random::spd(double lo, double hi) {
  const Eigen::Matrix<double, D, D> A = matrix<D, D>(1.0);
  // Dynamic size: one QR instantiation for every D.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Eigen::MatrixXd{A});
  const Eigen::Matrix<double, D, D> Q = Eigen::MatrixXd(qr.householderQ());
  Eigen::Matrix<double, D, 1> values;
  for (int i = 0; i < D; ++i) {
    values[i] = std::exp(uniform(std::log(lo), std::log(hi)));
  }
  const Eigen::Matrix<double, D, D> S = Q * values.asDiagonal() * Q.transpose();
  return 0.5 * (S + S.transpose());
}

robots::iiwa14::Matrix iiwa_mass_matrix_inverse(const robots::iiwa14::Vector& q) {
  return lu_inverse(robots::iiwa14::mass_matrix(q));
}

template Eigen::Matrix<double, 3, 3> Random::spd<3>(double, double);
template Eigen::Matrix<double, 7, 7> Random::spd<7>(double, double);

}  // namespace bondc::control::test
