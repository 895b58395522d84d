#!/usr/bin/env bash
# The agglomerate example of docs/lammps.md: 300 adhesive silica spheres hit a frozen bed at
# 2 and 10 m/s with pair_style microimpact on 2 MPI ranks; writes OUT_DIR/agglomerate_v*.csv,
# the LAMMPS logs, OUT_DIR/agglomerate.png and OUT_DIR/runtime.txt.
#   lammps/examples/agglomerate/run.sh BUILD_DIR [OUT_DIR]     (default OUT_DIR: ./agglomerate)
# VELOCITIES="2 10" and STEPS=250000 (5 us at dt = 2e-11 s) can be changed from the environment.
set -euo pipefail
build=$(cd "${1:?usage: run.sh BUILD_DIR [OUT_DIR]}" && pwd)
out=${2:-agglomerate}
here=$(cd "$(dirname "$0")" && pwd)
velocities=${VELOCITIES:-2 10}
steps=${STEPS:-250000}
mkdir -p "$out"
out=$(cd "$out" && pwd)
python=$(command -v /usr/bin/python3 || command -v python3)
"$python" "$here/make_agglomerate.py" 300 "$out/agglomerate.data" | tee "$out/runtime.txt"
for v0 in $velocities; do
  start=$(date +%s)
  mpirun --allow-run-as-root --oversubscribe -np 2 "$build/lammps/lmp_microimpact" -in "$here/in.agglomerate" \
      -var data "$out/agglomerate.data" -var v0 "$v0" -var steps "$steps" -var every 2500 \
      -var out "$out/agglomerate_v$v0.csv" -log "$out/log.v$v0" -screen none
  loop=$(awk '/^Loop time/ {print $4}' "$out/log.v$v0")
  echo "v0 = $v0 m/s: $steps steps in $(( $(date +%s) - start )) s wall ($loop s LAMMPS loop, 2 ranks)" |
    tee -a "$out/runtime.txt"
done
gnuplot -e "datadir='$out'; outdir='$out'; velocities='$velocities'" "$here/plot.gp"
echo "figure: $out/agglomerate.png"
