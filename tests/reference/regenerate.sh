#!/usr/bin/env bash
# Regenerate the committed Fortran reference outputs used by the cross-validation where no
# gfortran exists. Each file's header records the program, the deck, the compiler version and
# its flags (compiler_version() and compiler_options()).
#   tests/reference/regenerate.sh [BUILD_DIR]     (default: build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-"$root/build"}
cmake -S "$root" -B "$build" -DMICROIMPACT_WITH_FORTRAN=ON >/dev/null
cmake --build "$build" --target microimpact_f90 fortran_decks -j"$(nproc)" >/dev/null
f90="$build/bin/microimpact_f90"
ref="$root/tests/reference"
for toml in "$root"/cases/cor_*.toml; do
  name=$(basename "$toml" .toml)
  "$f90" sweep "$build/decks/$name.nml" "$ref/$name.txt"
  "$f90" thresholds "$build/decks/$name.nml" "$ref/$name.thresholds.txt"
done
for toml in "$root"/cases/traj_*.toml; do
  name=$(basename "$toml" .toml)
  "$f90" run "$build/decks/$name.nml" - "$ref/$name.txt" "$ref/$name.trace.txt"
done
echo "reference outputs written to $ref"
