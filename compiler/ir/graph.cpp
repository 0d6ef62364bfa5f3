#include "ir/graph.h"

#include <array>
#include <utility>

namespace bondc::ir {
namespace {
constexpr std::array<std::pair<ElementKind, const char*>, 12> kKinds = {{
    {ElementKind::kSe, "Se"}, {ElementKind::kSf, "Sf"}, {ElementKind::kC, "C"},
    {ElementKind::kI, "I"}, {ElementKind::kR, "R"}, {ElementKind::kTF, "TF"},
    {ElementKind::kGY, "GY"}, {ElementKind::kMTF, "MTF"}, {ElementKind::kMGY, "MGY"},
    {ElementKind::kZero, "0"}, {ElementKind::kOne, "1"}, {ElementKind::kPort, "port"},
}};
}  // namespace

const char* kind_name(ElementKind kind) {
  for (auto [k, name] : kKinds)
    if (k == kind) return name;
  return "?";
}

std::optional<ElementKind> parse_kind(const std::string& text) {
  for (auto [k, name] : kKinds)
    if (k != ElementKind::kPort && text == name) return k;
  return std::nullopt;
}

}  // namespace bondc::ir
