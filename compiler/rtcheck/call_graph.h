#pragma once
/// @file
/// The call graph rtcheck analyses: every function reachable from the entry
/// points, the calls between them with their sites, and the hazards found in
/// their bodies. It is plain data, built from a Clang AST by
/// graph_builder.h, so that the analysis (analysis.h) does not depend on
/// Clang.

#include <string>
#include <vector>

#include "rtcheck/category.h"

namespace bondc::rtcheck {

/// A source position as printed: the file (relative to the working directory
/// when it is below it), 1-based line and column.
struct Location {
  std::string file;
  unsigned line = 0;
  unsigned column = 0;

  friend bool operator==(const Location&, const Location&) = default;
  friend auto operator<=>(const Location&, const Location&) = default;
};

/// "file:line:col".
std::string to_string(const Location& where);

/// A function whose body is visible.
struct Function {
  std::string name;  ///< qualified, with template arguments
  Location location;
  /// Defined outside system headers (the standard library and Eigen are
  /// system code): hazards in user code are reported where they are.
  bool user_code = false;
};

/// A call from `caller` to `callee` (indices into CallGraph::functions).
/// Implicit calls (destructors of locals and temporaries, member
/// initialisers) are calls too.
struct Call {
  int caller = 0;
  int callee = 0;
  Location where;
};

/// Something in a function's body that breaks a real-time rule: a `new`
/// expression, a `throw`, a call to `malloc` or `pthread_mutex_lock`, the
/// construction of a dynamic-size Eigen matrix, a virtual call.
struct Hazard {
  int function = 0;
  Category category = Category::kHeap;
  std::string what;   ///< e.g. "call to 'malloc'", "'throw' expression"
  std::string label;  ///< its name in a call chain, e.g. "malloc", "throw"
  Location where;
};

/// A call whose effects cannot be checked: a function without a visible
/// body that no rule knows, or an indirect call.
struct Unverified {
  std::string what;  ///< e.g. "'ext' has no visible body and is not noexcept"
  std::string key;   ///< one report per key (the callee, or the site)
  Location where;
};

/// The graph of one translation unit, restricted to what the entry points
/// reach.
struct CallGraph {
  std::vector<Function> functions;
  std::vector<Call> calls;  ///< in the order the bodies were walked
  std::vector<Hazard> hazards;
  std::vector<Unverified> unverified;
  std::vector<int> entries;  ///< indices into functions
};

}  // namespace bondc::rtcheck
