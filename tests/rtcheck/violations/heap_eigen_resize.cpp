// A member matrix resized in the control loop (sized once in the
// constructor would be fine).
#include <Eigen/Core>

class Estimator {
 public:
  void step(int n) {
    P_.resize(n, n);
    P_.setIdentity();
  }

 private:
  Eigen::MatrixXd P_;
};
