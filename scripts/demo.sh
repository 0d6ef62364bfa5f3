#!/usr/bin/env bash
# The main job: builds bondc, checks, analyses and draws every bundled model
# (models/bondgraphs, a one-line report each, diagrams in out/diagrams/*.svg),
# then runs a closed-loop experiment of the dissertation on the simulated
# iiwa with the controllers generated from models/bondgraphs/controllers:
# ch3-line by default, or the one named (ch3-line, ch3-circle,
# ch4-collision). It prints the RMSE table and where the CSV, plots and
# summary are (out/experiments/NAME/).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
experiment=${1:-ch3-line}
"$root/scripts/build.sh"
build/compiler/bondc report models/bondgraphs models/bondgraphs/robots models/bondgraphs/controllers -o out/diagrams
build/compiler/bondc experiment "$experiment" --out "out/experiments/$experiment"
