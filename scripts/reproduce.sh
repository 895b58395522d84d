#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build, and reproduce
# every figure of the paper (curves, trajectories, thresholds, PNG/SVG figures).
#   scripts/reproduce.sh [OUT_DIR]      (default: results/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-"$root/results"}
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE= >/dev/null
cmake --build "$root/build" -j"$(nproc)"
"$root/build/bin/microimpact" reproduce --out "$out"
echo "figures, curves and thresholds are in $out"
