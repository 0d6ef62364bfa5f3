#pragma once
/// @file
/// How `--entry` names select entry points.

#include <string_view>

namespace bondc::rtcheck {

/// Whether `pattern` selects the function with plain qualified name `name`
/// (no template arguments, e.g. "bondc::control::JointPdGravity::step").
/// The pattern matches the whole name or any tail of it that starts after a
/// "::", so "step" selects every method and function called step and
/// "JointPdGravity::step" one class's. `*` matches any characters, "::"
/// included: "bondc::robots::*" selects every function in that namespace.
bool matches_entry(std::string_view pattern, std::string_view name);

}  // namespace bondc::rtcheck
