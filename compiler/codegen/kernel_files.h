#pragma once
/// @file
/// The controller kernels with an eigen-decomposition (task inertia,
/// nullspace projection and damping, the consistent task hierarchy),
/// compiled once per program for a robot's joint count instead of in every
/// file that includes a controller: bondc_kernels_<n>.h (and
/// bondc_task_kernels.h, which it includes) declares their explicit
/// instantiations; bondc_kernels_<n>.cpp, bondc_kernels_<n>_damping.cpp
/// (the n x n eigen-decomposition apart, for the compiler's memory) and
/// bondc_task_kernels.cpp (the task-space sizes, shared by all joint counts)
/// define them. Their text depends on n only. A program built with BONDC_PRECOMPILED_KERNELS
/// (bondc::kernels) takes the sizes that library has from it.

#include <cstddef>
#include <string>
#include <vector>

#include "codegen/generated_file.h"

namespace bondc::codegen {

std::string kernel_header_name(std::size_t dof);

std::vector<GeneratedFile> kernel_files(std::size_t dof);

}  // namespace bondc::codegen
