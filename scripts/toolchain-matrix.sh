#!/usr/bin/env bash
# The toolchain matrix of docs/toolchains.md: gfortran and flang-new-19 against g++ and
# clang++-19 at -O0, -O2, -O3, -O3 -march=native, FMA, -Ofast and x87, cross-validated at the
# strict and the physical tier, plus a deliberately wrong port; rewrites the tables of
# docs/toolchains.md. Not part of the default test run: about 25 builds of one program each.
#   scripts/toolchain-matrix.sh [--work DIR] [--sets O0,O2,O3,O3n,fma,ofast,x87] [--no-docs] [--jobs N] [--report-only]
# Needs the packages of scripts/install-deps.sh (clang-19 and flang-19 among them).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
for tool in gfortran g++ gcc clang++-19 clang-19 flang-new-19 cmake python3; do
  command -v "$tool" >/dev/null || { echo "toolchain-matrix: $tool not found (scripts/install-deps.sh)" >&2; exit 2; }
done
exec python3 "$root/scripts/toolchain_matrix.py" "$@"
