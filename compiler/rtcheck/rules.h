#pragma once
/// @file
/// What rtcheck knows about functions by name: the C library, POSIX, and the
/// parts of the C++ standard library whose bodies are not visible or whose
/// effect is the point (a stream insertion is I/O whatever it calls).
///
/// Names are plain qualified names: no template arguments and no inline
/// namespaces (`std::basic_string`, not `std::__cxx11::basic_string<char>`).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rtcheck/category.h"

namespace bondc::rtcheck {

/// A called function as the rules see it.
struct Callee {
  std::string name;    ///< e.g. "pthread_mutex_lock", "std::basic_ostream::flush"
  std::string record;  ///< the enclosing class, e.g. "std::basic_ostream", or empty
  /// The classes among the parameter types (references and pointers
  /// stripped), e.g. {"std::basic_ostream"} for `operator<<(ostream&, int)`.
  std::vector<std::string> parameter_records;
};

/// A rule's verdict on a call.
struct Verdict {
  enum Kind {
    kHazard,  ///< the call breaks a rule: `category`, `reason`
    kPure,    ///< known harmless without a body (math.h, memcpy, assert)
  } kind = kHazard;
  Category category = Category::kHeap;
  std::string_view reason;  ///< e.g. "C heap", "stream I/O", "lock"
};

/// The verdict of the rules on a call to `callee`, or nothing when no rule
/// knows it (then its body decides, or it is unverified when it has none).
std::optional<Verdict> classify(const Callee& callee);

/// The verdict on a call to `callee` when its body is not visible and
/// classify() knows nothing: members of the allocating standard containers,
/// std::basic_string and std::function allocate (libstdc++ declares many of
/// them `extern template`, so their bodies are not instantiated here).
std::optional<Verdict> classify_without_body(const Callee& callee);

}  // namespace bondc::rtcheck
