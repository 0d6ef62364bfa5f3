#!/usr/bin/env bash
# The main job: builds bondc, checks, analyses and draws every bundled model
# (models/bondgraphs, a one-line report each, diagrams in out/diagrams/*.svg),
# then runs a closed-loop experiment of the dissertation on the simulated
# iiwa with the controllers generated from models/bondgraphs/controllers:
# ch3-line by default, or the one named (ch3-line, ch3-circle,
# ch4-collision). It prints the RMSE table and where the CSV, plots and
# summary are (out/experiments/NAME/). Last, `bondc run` runs a scenario on
# a robot the project was not tuned for: Cartesian impedance on the Franka
# Panda (models/scenarios/panda_cartesian_impedance.toml, out/runs/).
#
# It builds only what it runs, bondc, bondc-experiment and bondc-run (no
# tests, no benchmarks), in build-demo/ (-O2 without debug information), so that it
# shares no CMake cache with the developers' build/ (scripts/test.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
experiment=${1:-ch3-line}
"$root/scripts/setup.sh"
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build-demo -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS_RELEASE="-O2 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" \
  -DBONDC_BUILD_TESTS=OFF -DBONDC_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-demo -j "$jobs" --target bondc bondc-experiment bondc-run
build-demo/compiler/bondc report models/bondgraphs models/bondgraphs/robots models/bondgraphs/controllers -o out/diagrams
build-demo/compiler/bondc experiment "$experiment" --out "out/experiments/$experiment"
build-demo/compiler/bondc run models/scenarios/panda_cartesian_impedance.toml --out out/runs/panda_cartesian_impedance
