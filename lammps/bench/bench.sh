#!/usr/bin/env bash
# Steps per second of pair_style microimpact (through lmp_microimpact) against LAMMPS's own
# gran/hertz/history with and without friction (Debian's lmp and lmp_microimpact), on the
# systems of in.bench: best of REPEAT runs of NSTEPS steps, on 1 and 2 ranks.
#   lammps/bench/bench.sh BUILD_DIR      (NSTEPS=20000 REPEAT=5 by default)
set -euo pipefail
build=${1:?usage: bench.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
nsteps=${NSTEPS:-20000}
repeat=${REPEAT:-5}
mpirun=(mpirun --allow-run-as-root --oversubscribe)
lmp=("$build/lammps/lmp_microimpact")

one_run() {  # np pstyle lat a n -> "seconds pair% contacts"
  "${mpirun[@]}" -np "$1" "${lmp[@]}" -in "$here/in.bench" -log none -echo none -nocite \
      -var pstyle "$2" -var lat "$3" -var a "$4" -var n "$5" -var nsteps "$nsteps" |
    awk -v n="$nsteps" '/^Loop time/ {t = $4} /^Pair / {p = $NF} $1 == n {c = $2 / 2} END {print t, p, c}'
}

printf "%-4s %-12s %3s %10s %7s %9s\n" system pair_style np steps/s Pair% contacts
styles=(microimpact hertz hertznofric)
for system in "fcc fcc 1.6954e-6 5" "gas sc 1.3e-6 8"; do
  read -r name lat a n <<< "$system"
  for np in 1 2; do
    declare -A best=() pair=() contacts=()
    # The styles take turns, so that a change of the machine's load hits all of them alike.
    for _ in $(seq "$repeat"); do
      for pstyle in "${styles[@]}"; do
        read -r t p c <<< "$(one_run "$np" "$pstyle" "$lat" "$a" "$n")"
        sps=$(awk -v n="$nsteps" -v t="$t" 'BEGIN {printf "%.0f", n / t}')
        if ((sps > ${best[$pstyle]:-0})); then best[$pstyle]=$sps; pair[$pstyle]=$p; contacts[$pstyle]=$c; fi
      done
    done
    for pstyle in "${styles[@]}"; do
      printf "%-4s %-12s %3s %10s %7s %9s\n" "$name" "$pstyle" "$np" "${best[$pstyle]}" "${pair[$pstyle]}" \
             "${contacts[$pstyle]}"
    done
    unset best pair contacts
  done
done
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
