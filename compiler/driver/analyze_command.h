#pragma once
// `bondc analyze`: dexterity and task-conflict analysis of a URDF robot
// (dexterity/). Kept apart from main.cpp, which only dispatches to it.

#include <string>
#include <vector>

namespace bondc {

/// The help text of `bondc analyze`.
extern const char* const kAnalyzeHelp;

/// Runs `bondc analyze` with the arguments that follow the command name.
/// Returns the exit status: 0 success, 1 bad input, 2 wrong usage.
int run_analyze(const std::vector<std::string>& args);

}  // namespace bondc
