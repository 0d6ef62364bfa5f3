#pragma once
// `bondc simulate`: generates the model's C++, compiles it into a shared
// object with the system compiler, loads it and runs it with SUNDIALS
// (simulate/). Kept apart from main.cpp, which only dispatches to it.

#include <string>
#include <vector>

namespace bondc {

/// The help text of `bondc simulate`.
extern const char* const kSimulateHelp;

/// Runs `bondc simulate` with the arguments that follow the command name.
/// Returns the exit status: 0 success, 1 bad model or failed run, 2 usage.
int run_simulate(const std::vector<std::string>& args);

}  // namespace bondc
