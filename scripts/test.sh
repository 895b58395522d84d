#!/usr/bin/env bash
# Build and run every test (Fortran reference, C++ unit and physics tests, cross-validation,
# command line, figures, the LAMMPS pair style, the Python module) on a fresh Debian 12 machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE= >/dev/null
cmake --build "$root/build" -j"$(nproc)"
cd "$root/build"
ctest --output-on-failure -j"$(nproc)"
