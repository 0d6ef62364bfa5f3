#include "rtcheck/category.h"

#include <array>

namespace bondc::rtcheck {

namespace {
constexpr std::array<std::string_view, kNumCategories> kNames = {"heap",      "exception", "blocking",
                                                                 "recursion", "virtual",   "suppression"};
}  // namespace

std::string_view name(Category c) { return kNames[static_cast<std::size_t>(c)]; }

std::optional<Category> parse_category(std::string_view text) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == text) return static_cast<Category>(i);
  return std::nullopt;
}

}  // namespace bondc::rtcheck
