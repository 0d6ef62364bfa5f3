#pragma once
/// @file
/// The plots of a trajectory analysis, drawn by scripts/plot_dexterity.py
/// (python3 and matplotlib, Debian's python3-matplotlib) from the CSV files.

#include <string>

namespace bondc::dexterity {

/// Runs the plot script on `directory` (which holds frame.csv and, with
/// tasks, tasks.csv) without a shell, with /usr/bin/python3 (Debian's, where
/// python3-matplotlib installs) or else the python3 on PATH. Returns an empty string when the PNGs
/// were written, otherwise what is missing and how to get it.
[[nodiscard]] std::string run_plot_script(const std::string& directory);

}  // namespace bondc::dexterity
