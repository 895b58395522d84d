#!/usr/bin/env bash
# Steps per second of pair_style microimpact (through lmp_microimpact) against LAMMPS's own
# gran/hertz/history with and without friction (Debian's lmp and lmp_microimpact), on the
# systems of in.bench: best of REPEAT runs of NSTEPS steps, on 1 and 2 ranks; and on the
# polydisperse packing of in.poly (make_packing.py: NPOLY spheres, radii 0.4-1.2 um, two
# materials, positions held, spins free) against gran/hertz/history with friction and pair
# granular (dmt, tangential mindlin), POLY_STEPS steps. Columns: the best steps/s, its Pair %,
# the contacts at the first and the last step, and the pair style's ns per contact and step.
#   lammps/bench/bench.sh BUILD_DIR      (NSTEPS=20000 REPEAT=5 NPOLY=4000 POLY_STEPS=1000)
#   SYSTEMS=poly (or lattice): one of the two only; PLUGIN=FILE.so: that build of the plugin
#   instead of the one beside lmp_microimpact, to compare two builds in the same binary
#   (POLY_STYLES="microimpact_af hertz granular" for a build without the surface-energy keys);
#   BEFORE=FILE.so: the polydisperse microimpact styles also with that build (rows
#   STYLE@before), taking turns with the others, so that both builds see the same load.
set -euo pipefail
build=${1:?usage: bench.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
nsteps=${NSTEPS:-20000}
repeat=${REPEAT:-5}
systems=${SYSTEMS:-lattice poly}
mpirun=(mpirun --allow-run-as-root --oversubscribe)
lmp=("$build/lammps/lmp_microimpact")
[[ -n ${PLUGIN:-} ]] && lmp+=(-plugin "$PLUGIN")

run_input() {  # np input steps -var ... -> "seconds pair% contacts_first contacts_last"
  local np=$1 input=$2 steps=$3
  shift 3
  "${mpirun[@]}" -np "$np" "${lmp[@]}" -in "$input" -log none -echo none -nocite -var nsteps "$steps" "$@" |
    awk -v n="$steps" '/^Loop time/ {t = $4} /^Pair / {p = $NF} $1 == 0 {c0 = $2 / 2} $1 == n {c = $2 / 2}
                       END {print t, p, c0, c}'
}

# The best of REPEAT runs of each style of the array `styles`, the styles taking turns (so
# that a change of the machine's load hits all of them alike), on 1 and 2 ranks.
best_of() {  # name steps one_run-function
  local name=$1 steps=$2 run=$3 np pstyle t p c0 c sps
  for np in 1 2; do
    declare -A best=() pair=() contacts=() ns=()
    for _ in $(seq "$repeat"); do
      for pstyle in "${styles[@]}"; do
        read -r t p c0 c <<< "$("$run" "$np" "$pstyle")"
        sps=$(awk -v n="$steps" -v t="$t" 'BEGIN {printf "%.0f", n / t}')
        if ((sps > ${best[$pstyle]:-0})); then
          best[$pstyle]=$sps; pair[$pstyle]=$p; contacts[$pstyle]="$c0 $c"
          ns[$pstyle]=$(awk -v n="$steps" -v t="$t" -v p="$p" -v c="$c" 'BEGIN {printf "%.1f", 1e9 * t * p / 100 / n / c}')
        fi
      done
    done
    for pstyle in "${styles[@]}"; do
      printf "%-4s %-20s %3s %10s %7s %9s %9s %8s\n" "$name" "$pstyle" "$np" "${best[$pstyle]}" "${pair[$pstyle]}" \
             ${contacts[$pstyle]} "${ns[$pstyle]}"
    done
    unset best pair contacts ns
  done
}

lattice_run() { run_input "$1" "$here/in.bench" "$nsteps" -var pstyle "$2" -var lat "$lat" -var a "$a" -var n "$n"; }
poly_run() {  # np style[@before]
  local plugin=()
  [[ $2 == *@before ]] && plugin=(-plugin "$BEFORE")
  run_input "$1" "$here/in.poly" "$poly_steps" -var pstyle "${2%@before}" -var data "$work/packing.data" "${plugin[@]}"
}

printf "%-4s %-20s %3s %10s %7s %9s %9s %8s\n" system pair_style np steps/s Pair% contacts@0 contacts ns/c/step
if [[ $systems == *lattice* ]]; then
  styles=(microimpact hertz hertznofric)
  for system in "fcc fcc 1.6954e-6 5" "gas sc 1.3e-6 8"; do
    read -r name lat a n <<< "$system"
    best_of "$name" "$nsteps" lattice_run
  done
fi
if [[ $systems == *poly* ]]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  python3 "$here/make_packing.py" "${NPOLY:-4000}" "$work/packing.data" > /dev/null
  poly_steps=${POLY_STEPS:-1000}
  read -r -a styles <<< "${POLY_STYLES:-microimpact microimpact_t hertz granular}"
  [[ -n ${BEFORE:-} ]] && styles+=(microimpact@before microimpact_t@before)
  best_of poly "$poly_steps" poly_run
fi
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
