// The explicit instantiations the kernel headers declare under
// BONDC_PRECOMPILED_KERNELS: the kernels with an eigen-decomposition, for the
// iiwa's sizes (7 joints, 6-row and 3-row task blocks). A file that includes
// the headers with the macro defined calls these instead of instantiating
// them (docs/design.md, "Precompiled kernels").

#include "bondc/control/consistent_task_hierarchy.h"
#include "bondc/control/joint_damping.h"
#include "bondc/control/nullspace_projection.h"
#include "bondc/control/task_inertia.h"

#ifndef BONDC_PRECOMPILED_KERNELS
#error "compile with BONDC_PRECOMPILED_KERNELS (bondc_runtime_kernels defines it)"
#endif

namespace bondc::control {

template TaskInertia<3> task_inertia<3>(const Eigen::Matrix<double, 3, 3>&, const Eigen::Matrix<double, 3, 1>&, int,
                                        double) noexcept;
template TaskInertia<6> task_inertia<6>(const Eigen::Matrix<double, 6, 6>&, const Eigen::Matrix<double, 6, 1>&, int,
                                        double) noexcept;
template NullspaceProjector<7> nullspace_projector<7>(const Eigen::Matrix<double, 6, 7>&,
                                                      const Eigen::Matrix<double, 7, 7>&, TaskRows, double) noexcept;
template JointDamping<7> complete_nullspace_damping<7>(const Eigen::Matrix<double, 7, 7>&, double, double) noexcept;
template class ConsistentTaskHierarchy<7>;

}  // namespace bondc::control
