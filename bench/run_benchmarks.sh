#!/usr/bin/env bash
# Performance figures on this machine (docs/performance.md):
#  1. impacts/s and force evaluations/s for one impact at 0.05, 1 and 50 m/s, elastic and
#     p_f = 500 MPa (Google Benchmark, reference scheme and adaptive mode);
#  2. the wall time of the whole `microimpact reproduce` (with and without figures);
#  3. the C++ reference scheme against the Fortran reference on the same sweep, serial, as a
#     ratio of wall times (best of 5), and the C++ sweep on all cores;
#  4. `microimpact scatter` of 10 000 samples x 60 velocities on 2 cores with the adaptive
#     integrator (issue 14's target: under 60 s), wall and CPU (user) time, and the load.
#  5. the same sweep through the Python module (Case.sweep), serial, against the program.
#  6. a 3-parameter fit to 30 points (microimpact-fit-timing), CPU and wall time.
#  7. with --baseline REV: the same build of the commit REV (its sources from `git archive`, in
#     BUILD_DIR/baseline), and sections 1 (the reference scheme), 2 and 3 before and after, as
#     ratios, on the same machine in the same run; the two builds' sweeps compared bit for bit;
#     the adaptive mode's impacts one at a time and in lanes (simulate_all) before and after;
#     then a scatter and the fit of section 6 with each integrator, CPU time before and after,
#     the scatter's samples compared byte for byte, the fitted keys line by line.
#  (1. includes whole paper curves per integrator and scatter samples, bench_curves.cpp, and
#   the step's latency against 1 to 4 impacts at once, bench_lanes.cpp, and the
#   adaptive integrator's GSL steps against its lane-wise step, bench_adaptive_steps.cpp.)
#   bench/run_benchmarks.sh [--baseline REV] [BUILD_DIR]     (default: build/)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
baseline=""
if [[ ${1:-} == --baseline ]]; then baseline=${2:?--baseline needs a commit}; shift 2; fi
build=${1:-"$root/build"}
cmake -S "$root" -B "$build" >/dev/null
cmake --build "$build" -j"$(nproc)" >/dev/null
bin="$build/bin"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The programs of commit $baseline, built as this build is (its compilers and launchers).
build_baseline() {
  local src="$build/baseline/src" out="$build/baseline/build" cache="$build/CMakeCache.txt"
  rm -rf "$src" && mkdir -p "$src"
  git -C "$root" archive "$baseline" | tar -x -C "$src"
  local flags=()
  for var in CMAKE_BUILD_TYPE CMAKE_CXX_COMPILER CMAKE_Fortran_COMPILER CMAKE_CXX_COMPILER_LAUNCHER \
             CMAKE_C_COMPILER_LAUNCHER MICROIMPACT_FP_FLAGS; do
    local value; value=$(sed -n "s/^$var:[A-Z]*=//p" "$cache")
    flags+=("-D$var=$value")
  done
  cmake -S "$src" -B "$out" "${flags[@]}" >/dev/null
  cmake --build "$out" -j"$(nproc)" --target microimpact microimpact-bench microimpact-fit-timing >/dev/null
  echo "$out/bin"
}

# Best wall time in seconds of N runs of a command.
best_of() {
  local n=$1; shift
  local best=""
  for ((i = 0; i < n; i++)); do
    local t0 t1 dt
    t0=$EPOCHREALTIME; "$@" >/dev/null 2>&1; t1=$EPOCHREALTIME
    dt=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
    if [[ -z $best ]] || awk -v d="$dt" -v b="$best" 'BEGIN { exit !(d < b) }'; then best=$dt; fi
  done
  printf '%.3f' "$best"
}

echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "# compilers: $(g++ --version | head -1); $(gfortran --version 2>/dev/null | head -1 || echo 'no gfortran')"
echo
echo "## 1. One impact"
"$bin/microimpact-bench" --benchmark_min_time=0.2 --benchmark_counters_tabular=true 2>/dev/null

echo
echo "## 2. reproduce (all curves, thresholds and trajectories of the paper)"
echo "numbers only, --jobs $(nproc): $(best_of 3 "$bin/microimpact" reproduce --no-figures --out "$work/r1") s"
echo "with figures,  --jobs $(nproc): $(best_of 3 "$bin/microimpact" reproduce --out "$work/r2") s"
echo "numbers only, --jobs 1:      $(best_of 3 "$bin/microimpact" reproduce --no-figures --jobs 1 --out "$work/r3") s"

echo
echo "## 3. C++ against Fortran, same sweep (p_f = 500 MPa, alpha_d = 0.35, 1200 points)"
sed 's/^#.*//' "$root/cases/cor_pf500_d035.toml" > "$work/long.toml"
echo "n_points = 1200" >> "$work/long.toml"
"$bin/microimpact" deck "$work/long.toml" --out "$work/long.nml"
if [[ -x $bin/microimpact_f90 ]]; then
  tf=$(best_of 5 "$bin/microimpact_f90" sweep "$work/long.nml" "$work/long.txt")
  tc=$(best_of 5 "$bin/microimpact" sweep "$work/long.toml" --jobs 1 --out "$work/long.csv")
  tp=$(best_of 5 "$bin/microimpact" sweep "$work/long.toml" --jobs 0 --out "$work/long_par.csv")
  echo "Fortran (serial):        $tf s"
  echo "C++ reference (serial):  $tc s"
  echo "C++/Fortran ratio:       $(awk -v c="$tc" -v f="$tf" 'BEGIN { printf "%.3f", c / f }')"
  echo "C++ on $(nproc) cores:          $tp s"
  "$bin/microimpact-compare" --quiet "$work/long.txt" "$work/long.csv" | tail -1
  "$bin/microimpact-compare" --quiet "$work/long.csv" "$work/long_par.csv" | tail -1
else
  echo "no Fortran build: ratio not measured"
fi

echo
echo "## 4. scatter: 10 000 samples x 60 velocities, adaptive integrator, --jobs 2"
sed 's/^#.*//; s/^n_points.*//' "$root/cases/cor_pf500_d035.toml" > "$work/scatter.toml"
echo "n_points = 60" >> "$work/scatter.toml"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
TIMEFORMAT='%R s wall, %U s user CPU, %S s system'
{ time "$bin/microimpact" scatter "$work/scatter.toml" --vary yield_strength=lognormal:500e6:0.3 \
    --vary damping=uniform:0.25:0.45 --samples 10000 --seed 1 --jobs 2 --out "$work/scatter" --no-figures \
    >/dev/null 2>&1; } 2>&1
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"

echo
echo "## 5. The Python module, the same sweep (Case.sweep, serial)"
python=$(sed -n 's/^Python3_EXECUTABLE:FILEPATH=//p' "$build/CMakeCache.txt")
if [[ -f $build/python/microimpact/__init__.py && -n $python ]]; then
  sweep_py='import sys, microimpact; microimpact.Case.from_file(sys.argv[1]).sweep(jobs=1, progress=False)'
  ti=$(best_of 5 env PYTHONPATH="$build/python" "$python" -W ignore -c 'import microimpact')
  ts=$(best_of 5 env PYTHONPATH="$build/python" "$python" -W ignore -c "$sweep_py" "$work/long.toml")
  tc=$(best_of 5 "$bin/microimpact" sweep "$work/long.toml" --jobs 1 --out "$work/long.csv")
  echo "python -c 'import microimpact':       $ti s"
  echo "the import and Case.sweep (serial):  $ts s"
  echo "microimpact sweep --jobs 1:          $tc s"
  echo "(sweep - import)/program ratio:      $(awk -v s="$ts" -v i="$ti" -v c="$tc" 'BEGIN { printf "%.3f", (s - i) / c }')"
else
  echo "no Python module in $build: not measured"
fi

echo
echo "## 6. fit: 3 free keys (yield_strength, damping, adhesion_force) to 30 points (cpp/tools/fit_timing.cpp)"
"$bin/microimpact-fit-timing" --jobs 1,2
"$bin/microimpact-fit-timing" --integrator reference --jobs 2

if [[ -z $baseline ]]; then exit 0; fi
echo
echo "## 7. Before and after: $(git -C "$root" rev-parse --short "$baseline") (before) against this build (after)"
old=$(build_baseline)
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
ratio() { awk -v b="$1" -v a="$2" 'BEGIN { printf "%.2f", b / a }'; }
# impacts/s (CPU time) of one benchmark of a build's microimpact-bench.
rate() {
  "$1" --benchmark_filter="^$2\$" --benchmark_min_time=0.5 --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i ~ /impacts\/s/) c = i } NR > 1 { printf "%.0f", $c }'
}
b=$(rate "$old/microimpact-bench" curve/reference/cor_pf500_d035)
s1=$(rate "$bin/microimpact-bench" curve/reference/cor_pf500_d035)
l4=$(rate "$bin/microimpact-bench" lanes/4/cor_pf500_d035)
echo "cor_pf500_d035 (120 impacts), one thread, impacts/s CPU: before $b; after: one at a time $s1 ($(ratio "$s1" "$b")x), 4 lanes $l4 ($(ratio "$l4" "$b")x)"
# The adaptive mode: the baseline's one impact at a time (simulate_all before the lanes did
# that too) against this build's one at a time and simulate_all (4 lanes).
ab=$(rate "$old/microimpact-bench" curve/adaptive/cor_pf500_d035)
a1=$(rate "$bin/microimpact-bench" curve/adaptive/cor_pf500_d035)
a4=$(rate "$bin/microimpact-bench" batch/adaptive/cor_pf500_d035)
echo "cor_pf500_d035 adaptive, one thread, impacts/s CPU: before $ab; after: one at a time $a1 ($(ratio "$a1" "$ab")x), simulate_all in 4 lanes $a4 ($(ratio "$a4" "$ab")x)"
tb=$(best_of 5 "$old/microimpact" sweep "$work/long.toml" --jobs 1 --out "$work/long_old.csv")
ta=$(best_of 5 "$bin/microimpact" sweep "$work/long.toml" --jobs 1 --out "$work/long.csv")
echo "sweep of 1200 points, --jobs 1: before $tb s, after $ta s, speed-up $(ratio "$tb" "$ta")"
if [[ -x $bin/microimpact_f90 ]]; then
  tf=$(best_of 5 "$bin/microimpact_f90" sweep "$work/long.nml" "$work/long.txt")
  echo "C++/Fortran ($tf s): before $(ratio "$tb" "$tf"), after $(ratio "$ta" "$tf")"
fi
rb=$(best_of 5 "$old/microimpact" reproduce --no-figures --out "$work/r_old")
ra=$(best_of 5 "$bin/microimpact" reproduce --no-figures --out "$work/r_new")
echo "reproduce --no-figures, --jobs $(nproc): before $rb s, after $ra s, speed-up $(ratio "$rb" "$ra")"
"$bin/microimpact-compare" --quiet --max-ulp 0 "$work/long_old.csv" "$work/long.csv" | tail -1

# Scatter with each integrator, before and after: CPU (user + system) time of the whole
# command, best of 3, and the two builds' samples compared byte for byte; then the fit.
cpu_of() {
  local n=$1; shift
  local best=""
  for ((i = 0; i < n; i++)); do
    local t
    /usr/bin/time -o "$work/cpu" -f '%U %S' "$@" >/dev/null 2>&1 || true
    t=$(tail -1 "$work/cpu" | awk '{ printf "%.2f", $1 + $2 }')
    if [[ -z $best ]] || awk -v d="$t" -v b="$best" 'BEGIN { exit !(d < b) }'; then best=$t; fi
  done
  echo "$best"
}
before_after() {  # label, output file in the --out directory, then the command's arguments
  local label=$1 file=$2; shift 2
  local tb ta
  tb=$(cpu_of 3 "$old/microimpact" "$@" --out "$work/ba_old")
  ta=$(cpu_of 3 "$bin/microimpact" "$@" --out "$work/ba_new")
  local same="outputs differ"
  cmp -s "$work/ba_old/$file" "$work/ba_new/$file" && same="$file identical"
  echo "$label: CPU before $tb s, after $ta s, speed-up $(ratio "$tb" "$ta") ($same)"
  rm -rf "$work/ba_old" "$work/ba_new"
}
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
vary=(--vary yield_strength=lognormal:500e6:0.3 --vary damping=uniform:0.25:0.45 --seed 1 --jobs 2 --no-figures)
before_after "scatter 1000 x 60, adaptive" samples.csv scatter "$work/scatter.toml" "${vary[@]}" --samples 1000
before_after "scatter 100 x 60, reference" samples.csv scatter "$work/scatter.toml" "${vary[@]}" --samples 100 \
  --integrator reference
# The fit of section 6 (3 keys: a 2-key fit of examples/materials with --out took over a minute
# of CPU a run on a loaded machine, too long for this section).
for integrator in adaptive reference; do
  fb=$("$old/microimpact-fit-timing" --integrator $integrator --jobs 2 | tee "$work/fit_old.txt" | head -1)
  fa=$("$bin/microimpact-fit-timing" --integrator $integrator --jobs 2 | tee "$work/fit_new.txt" | head -1)
  same="fitted keys differ"
  cmp -s <(tail -n +2 "$work/fit_old.txt") <(tail -n +2 "$work/fit_new.txt") && same="fitted keys identical"
  echo "fit, $integrator: before: ${fb#fit 3 keys x 30 points, }"
  echo "fit, $integrator: after:  ${fa#fit 3 keys x 30 points, } ($same)"
done
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
