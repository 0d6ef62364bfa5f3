#pragma once
/// @file
/// The controllers linked into bondc experiment: every in-tree generated
/// controller (generated/controllers/<stem>_registry.cpp, `bondc generate
/// --registry-entry`), used for a scenario's model only while the front end
/// generates the same code from it (closedloop/controller_library.h).

#include "bondc/closedloop/controller_library.h"

namespace bondc::experiments {

/// The registry, built once.
const closedloop::ControllerRegistry& in_tree_controllers();

}  // namespace bondc::experiments
