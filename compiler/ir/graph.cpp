#include "ir/graph.h"

#include <array>
#include <sstream>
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

std::string range_text(const Param& p) {
  std::ostringstream s;
  s << "[" << p.lower << ", " << p.upper << "]";
  return s.str();
}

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

namespace {
constexpr std::array<std::pair<ControllerKind, const char*>, 8> kControllerKinds = {{
    {ControllerKind::kCartesianSpring, "CartesianSpring"},
    {ControllerKind::kCartesianDamper, "CartesianDamper"},
    {ControllerKind::kGravityCompensation, "GravityCompensation"},
    {ControllerKind::kJointSpring, "JointSpring"},
    {ControllerKind::kNullspaceProjection, "NullspaceProjection"},
    {ControllerKind::kNullspaceDamper, "NullspaceDamper"},
    {ControllerKind::kEnergyBudget, "EnergyBudget"},
    {ControllerKind::kDynamicDecoupling, "DynamicDecoupling"},
}};
}  // namespace

const char* controller_kind_name(ControllerKind kind) {
  for (auto [k, name] : kControllerKinds)
    if (k == kind) return name;
  return nullptr;
}

std::optional<ControllerKind> parse_controller_kind(const std::string& text) {
  for (auto [k, name] : kControllerKinds)
    if (text == name) return k;
  return std::nullopt;
}

const char* display_kind(const Element& e) {
  const char* c = controller_kind_name(e.controller);
  return c ? c : kind_name(e.kind);
}

}  // namespace bondc::ir
