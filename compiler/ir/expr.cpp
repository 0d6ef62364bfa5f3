#include "ir/expr.h"

#include <array>

namespace bondc::ir {

bool Expr::is_signal() const {
  switch (kind) {
    case Kind::kInput:
    case Kind::kState:
    case Kind::kTime:
    case Kind::kEffort:
    case Kind::kFlow: return true;
    default: break;
  }
  for (const Expr& a : args)
    if (a.is_signal()) return true;
  return false;
}

namespace {
constexpr std::array<Builtin, 18> kBuiltins = {{
    {"sin", 1}, {"cos", 1}, {"tan", 1}, {"asin", 1}, {"acos", 1}, {"atan", 1},
    {"atan2", 2}, {"exp", 1}, {"log", 1}, {"sqrt", 1}, {"abs", 1}, {"sign", 1},
    {"tanh", 1}, {"min", 2}, {"max", 2}, {"dot", 2}, {"norm", 1}, {"sum", 1},
}};
}  // namespace

const Builtin* find_builtin(std::string_view name) {
  for (const Builtin& b : kBuiltins)
    if (name == b.name) return &b;
  return nullptr;
}

std::vector<std::string> builtin_names() {
  std::vector<std::string> names;
  for (const Builtin& b : kBuiltins) names.emplace_back(b.name);
  return names;
}

}  // namespace bondc::ir
