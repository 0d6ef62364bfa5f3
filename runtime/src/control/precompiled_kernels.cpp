// The explicit instantiations the kernel headers declare under
// BONDC_PRECOMPILED_KERNELS: the kernels with an eigen-decomposition, for
// BONDC_PRECOMPILED_KERNELS_DOF joints (7, the iiwa's) and 6-row and 3-row
// task blocks. A file that includes
// the headers with the macro defined calls these instead of instantiating
// them (docs/design.md, "Precompiled kernels").

#include "bondc/control/consistent_task_hierarchy.h"
#include "bondc/control/joint_damping.h"
#include "bondc/control/nullspace_projection.h"
#include "bondc/control/spd_inverse.h"
#include "bondc/control/task_inertia.h"

#ifndef BONDC_PRECOMPILED_KERNELS
#error "compile with BONDC_PRECOMPILED_KERNELS (bondc_runtime_kernels defines it)"
#endif

namespace bondc::control {

template TaskInertia<3> task_inertia<3>(const Eigen::Matrix<double, 3, 3>&, const Eigen::Matrix<double, 3, 1>&, int,
                                        double) noexcept;
template TaskInertia<6> task_inertia<6>(const Eigen::Matrix<double, 6, 6>&, const Eigen::Matrix<double, 6, 1>&, int,
                                        double) noexcept;
constexpr int kDof = BONDC_PRECOMPILED_KERNELS_DOF;
template NullspaceProjector<kDof> nullspace_projector<kDof>(const Eigen::Matrix<double, 6, kDof>&,
                                                            const Eigen::Matrix<double, kDof, kDof>&, TaskRows,
                                                            double) noexcept;
template JointDamping<kDof> complete_nullspace_damping<kDof>(const Eigen::Matrix<double, kDof, kDof>&, double,
                                                             double) noexcept;
template class ConsistentTaskHierarchy<kDof>;
template Eigen::Matrix<double, kDof, kDof> spd_inverse<kDof>(const Eigen::Matrix<double, kDof, kDof>&) noexcept;

}  // namespace bondc::control
