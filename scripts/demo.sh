#!/usr/bin/env bash
# The main job: builds bondc, then checks, analyses and draws every bundled
# model (models/bondgraphs), printing a one-line report per model. Diagrams
# go to out/diagrams/*.svg.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
"$root/scripts/build.sh"
build/compiler/bondc report models/bondgraphs -o out/diagrams "$@"
