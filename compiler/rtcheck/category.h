#pragma once
/// @file
/// The kinds of real-time hazard rtcheck reports.

#include <optional>
#include <string_view>

namespace bondc::rtcheck {

/// What a finding is about. Each has a stable name, printed as
/// `[rt-NAME]` and written in suppressions as `allow(NAME)`.
enum class Category {
  kHeap,       ///< heap allocation or release
  kException,  ///< throw, try, or a call that throws
  kBlocking,   ///< locks, sleeps, threads, file and stream I/O, printf family
  kRecursion,  ///< a cycle in the call graph
  kVirtual,    ///< dynamic dispatch (a warning: the target is not known)
  kSuppression,  ///< a malformed suppression comment (cannot be suppressed)
};

/// The number of categories (for tables indexed by Category).
inline constexpr int kNumCategories = 6;

/// The stable name: "heap", "exception", "blocking", "recursion", "virtual",
/// "suppression".
std::string_view name(Category c);

/// The category with this stable name, if any.
std::optional<Category> parse_category(std::string_view name);

/// Virtual calls are warnings; everything else is an error.
inline bool is_warning(Category c) { return c == Category::kVirtual; }

}  // namespace bondc::rtcheck
