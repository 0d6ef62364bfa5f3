#pragma once
// The controller kernels with an eigen-decomposition, for the sizes the tests
// use, instantiated once in kernel_instances.cpp: explicit instantiation
// declarations, so that a test file that includes this header after the
// kernels compiles none of them itself. The kernels' headers are unchanged
// and stay header-only; only the test binaries opt in (generated controllers
// and the benchmarks instantiate the kernels where they use them, inlined).
// The code is the same template code, compiled with the same flags.

#include <Eigen/Core>

#include "bondc/control/joint_damping.h"
#include "bondc/control/nullspace_projection.h"
#include "bondc/control/task_inertia.h"

namespace bondc::control {

extern template TaskInertia<3> task_inertia<3>(const Eigen::Matrix<double, 3, 3>&, const Eigen::Matrix<double, 3, 1>&,
                                               int, double) noexcept;
extern template TaskInertia<6> task_inertia<6>(const Eigen::Matrix<double, 6, 6>&, const Eigen::Matrix<double, 6, 1>&,
                                               int, double) noexcept;
extern template NullspaceProjector<7> nullspace_projector<7>(const Eigen::Matrix<double, 6, 7>&,
                                                             const Eigen::Matrix<double, 7, 7>&, TaskRows,
                                                             double) noexcept;
extern template JointDamping<7> complete_nullspace_damping<7>(const Eigen::Matrix<double, 7, 7>&, double,
                                                              double) noexcept;

}  // namespace bondc::control
