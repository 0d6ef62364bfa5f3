#pragma once
/// @file
/// From a call graph to findings: where each hazard is reported, and the call
/// chain that reaches it.
///
/// A hazard in user code is reported where it is. A hazard in system code
/// (the standard library, Eigen) is reported at the call in user code that
/// leads to it, the way a user would fix it: `v.push_back(x)` allocates, not
/// `std::__new_allocator<double>::allocate`. So every call from user code
/// into system code that reaches a hazard of a category through system code
/// alone gives one finding of that category. Cycles in the call graph are
/// recursion hazards at one call of the cycle (in user code if the cycle has
/// any).

#include <string>
#include <vector>

#include "rtcheck/call_graph.h"

namespace bondc::rtcheck {

/// One step of a call chain: a function and where it is called (for the
/// entry point: where it is defined; for the last step: the hazard).
struct ChainLink {
  std::string name;
  Location where;
};

/// One reported problem.
struct Finding {
  Category category = Category::kHeap;
  std::string message;  ///< without the "[rt-...]" code
  Location where;
  /// From the entry point to the hazard: step -> f -> ... -> malloc.
  std::vector<ChainLink> chain;
};

/// The findings of `graph`, one per site and category, sorted by location.
std::vector<Finding> analyse(const CallGraph& graph);

}  // namespace bondc::rtcheck
