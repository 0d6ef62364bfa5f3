#pragma once
/// @file
/// The joint count bondc::kernels compiles the joint-space kernels for
/// (runtime/src/control/precompiled_kernels.cpp). Code compiled with
/// BONDC_PRECOMPILED_KERNELS (bondc::kernels defines it) links them, and the
/// task-space kernels (task_inertia<3>, <6>), from there; the kernel files
/// bondc generate writes for other joint counts compile their own
/// (docs/design.md, "Precompiled kernels").

#define BONDC_PRECOMPILED_KERNELS_DOF 7
