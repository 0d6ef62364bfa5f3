#pragma once
/// @file
/// Running one of bondc's plot scripts (python3 and matplotlib, Debian's
/// python3-matplotlib) on a directory of CSV files, without a shell: the
/// script `name` from <bin>/../share/bondc (support/install_layout.h), or
/// the file the environment variable `override_variable` names. Debian's
/// /usr/bin/python3 is tried first, where python3-matplotlib installs; a
/// python3 earlier on PATH (pyenv, a virtual environment) may lack it.

#include <string>

namespace bondc {

struct PlotOutcome {
  enum class Kind { kDrawn, kUnavailable, kFailed };
  Kind kind = Kind::kDrawn;
  /// For kUnavailable what is missing and how to get it; for kFailed which
  /// script failed.
  std::string message;
};

/// Runs `name` (e.g. "plot_experiment.py") with `directory` as its argument.
/// A script exits with status 3 when it cannot import matplotlib.
[[nodiscard]] PlotOutcome run_plot_script(const std::string& name, const std::string& override_variable,
                                          const std::string& directory);

}  // namespace bondc
