// The explicit instantiations kernel_instances.h declares.

#include "kernel_instances.h"

namespace bondc::control {

template TaskInertia<3> task_inertia<3>(const Eigen::Matrix<double, 3, 3>&, const Eigen::Matrix<double, 3, 1>&, int,
                                        double) noexcept;
template TaskInertia<6> task_inertia<6>(const Eigen::Matrix<double, 6, 6>&, const Eigen::Matrix<double, 6, 1>&, int,
                                        double) noexcept;
template NullspaceProjector<7> nullspace_projector<7>(const Eigen::Matrix<double, 6, 7>&,
                                                      const Eigen::Matrix<double, 7, 7>&, TaskRows, double) noexcept;
template JointDamping<7> complete_nullspace_damping<7>(const Eigen::Matrix<double, 7, 7>&, double, double) noexcept;

}  // namespace bondc::control
