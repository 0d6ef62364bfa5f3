#!/usr/bin/env bash
# Speed-up of `bondc campaign` with 1 and 2 MPI ranks on bench/campaign/
# scaling.toml (16 runs), with the load average before each: the figures
# of docs/benchmarks.md ("Campaigns on MPI ranks").
#   bench/campaign/scaling.sh BUILD_DIR [REPEATS]
set -euo pipefail
build=$(cd "${1:?usage: scaling.sh BUILD_DIR [REPEATS]}" && pwd)
repeats=${2:-3}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
# Warm the user's cache: the controller is compiled once, outside the timing.
"$build/compiler/bondc" campaign "$here/scaling.toml" --out warm --no-plots >/dev/null
for ranks in 1 2; do
  for ((i = 1; i <= repeats; i++)); do
    load=$(cut -d' ' -f1 /proc/loadavg)
    start=$(date +%s.%N)
    if [ "$ranks" = 1 ]; then
      "$build/compiler/bondc" campaign "$here/scaling.toml" --out "r$ranks-$i" --no-plots >/dev/null
    else
      mpirun --allow-run-as-root --oversubscribe -np "$ranks" \
        "$build/compiler/bondc" campaign "$here/scaling.toml" --out "r$ranks-$i" --no-plots >/dev/null
    fi
    end=$(date +%s.%N)
    cmp -s warm/results.csv "r$ranks-$i/results.csv" || { echo "results differ with $ranks ranks" >&2; exit 1; }
    run_s=$(awk -F, 'NR > 1 { s += $3 } END { printf "%.2f", s }' "r$ranks-$i/timing.csv")
    printf 'ranks %d  wall %6.2f s  sum of run times %6.2f s  load %s\n' "$ranks" "$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')" \
      "$run_s" "$load"
  done
done
