#pragma once
/// @file
/// Suppression comments: `// rtcheck: allow(heap) reason: sized once at
/// start-up` silences the findings of that category reported on the
/// comment's line or on the line below it.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rtcheck/category.h"

namespace bondc::rtcheck {

/// A well-formed suppression.
struct Suppression {
  std::vector<Category> categories;  ///< allow(heap, exception): several
  std::string reason;                ///< never empty
};

/// What a comment says to rtcheck.
struct SuppressionComment {
  std::optional<Suppression> suppression;  ///< set when well formed
  std::string error;                       ///< why not, otherwise
};

/// Parses one comment, including its `//` or `/* */`. A comment whose text
/// does not start with "rtcheck:" is not for rtcheck (nothing); one that
/// does must read `rtcheck: allow(CATEGORY[, CATEGORY...]) reason: TEXT`.
std::optional<SuppressionComment> parse_suppression(std::string_view comment);

}  // namespace bondc::rtcheck
