#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, and reproduce
# every figure of the paper (curves, trajectories, thresholds, PNG/SVG figures) with the
# fidelity report (OUT_DIR/report/index.html: the Fortran reference run on the same decks and
# every table compared with the C++'s), whose path it prints last.
#   scripts/reproduce.sh [OUT_DIR]      (default: results/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$root/results"}
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE= >/dev/null
cmake --build "$root/build" -j"$(nproc)"
report=$("$root/build/bin/microimpact" reproduce --report --out "$out")
echo "figures, curves and thresholds are in $out"
echo "the fidelity report: $report"
