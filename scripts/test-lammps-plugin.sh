#!/usr/bin/env bash
# The test lammps.plugin_load: pair_style microimpact loaded by the standard `plugin load` of
# LAMMPS's PLUGIN package, which Debian 12's LAMMPS lacks (docs/lammps.md, "Load"). A separate
# command, not part of scripts/test.sh: building LAMMPS takes 9 minutes of CPU
# (28 minutes wall on 2 busy cores).
#
#   scripts/test-lammps-plugin.sh [CTEST ARGUMENTS]      (default: -R '^lammps\.plugin_')
#
# 1. scripts/install-deps.sh: the Debian packages and the LAMMPS headers (root or sudo when
#    something is missing).
# 2. An lmp with the PLUGIN package, from the Debian source package of exactly the installed
#    LAMMPS version (apt-get source --download-only, deb-src from scripts/enable-deb-src.sh;
#    dpkg-source applies Debian's patches), built in $LAMMPS_PLUGIN_CACHE/lammps (default
#    build-lammps-plugin/ in the repository): LAMMPS's core and PLUGIN only (the test input
#    uses nothing else), as a shared library (a static lmp ignores `plugin load`), with MPI,
#    -O2 as Debian builds it, no OpenMP, JPEG, PNG, gzip or FFmpeg. Reused, not rebuilt, while
#    it was built by these flags from the installed version (the stamp file lammps/built-from).
# 3. The project in $LAMMPS_PLUGIN_CACHE/microimpact, configured with
#    -DMICROIMPACT_LMP_WITH_PLUGIN=<that lmp>; only the targets the lammps tests use are built.
# 4. ctest with the arguments given (any selection of the lammps tests, e.g. -L lammps).
#
# Builds run under nice. Each step prints its wall-clock and CPU time (user and sys, all its
# processes); the summary is also left in $LAMMPS_PLUGIN_CACHE/timing.txt.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cache=${LAMMPS_PLUGIN_CACHE:-$root/build-lammps-plugin}
jobs=$(nproc)
ctest_args=("$@")
if ((${#ctest_args[@]} == 0)); then ctest_args=(-R '^lammps\.plugin_'); fi
lammps_flags=(-DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS=-O2 -DBUILD_SHARED_LIBS=on -DPKG_PLUGIN=on
              -DBUILD_MPI=on -DBUILD_OMP=off -DLAMMPS_EXCEPTIONS=off
              -DWITH_JPEG=off -DWITH_PNG=off -DWITH_GZIP=off -DWITH_FFMPEG=off)
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
mkdir -p "$cache"
timing=$cache/timing.txt
: > "$timing"

# timed NAME COMMAND...: run COMMAND, append "NAME: wall, user, sys" to the summary and print it.
timed() {
  local name=$1
  shift
  echo "== $name"
  TIMEFORMAT="$name: %0R s wall, %0U s user, %0S s sys"
  { time "$@" 2>&4; } 4>&2 2>>"$timing"
  tail -n 1 "$timing"
}

lammps_version() { dpkg-query -W -f='${source:Version}' liblammps-dev; }   # e.g. 20220106.git7586adbb6a+ds1-2

# The source package of the installed version into $cache/lammps/src, Debian's patches applied.
get_lammps_source() {
  local dir=$cache/lammps
  rm -rf "$dir"
  mkdir -p "$dir/download"
  $sudo sh "$root/scripts/enable-deb-src.sh"
  (cd "$dir/download" && apt-get source -qq --download-only "lammps=$(lammps_version)" 2>&1 | grep -v "unsandboxed" || true)
  if ! ls "$dir"/download/lammps_*.dsc > /dev/null 2>&1; then
    echo "test-lammps-plugin: apt-get source lammps=$(lammps_version) failed (deb-src?)" >&2
    return 1
  fi
  # dpkg-source checks the files' sizes and checksums; it warns that it cannot check the .dsc's
  # own signature without debian-keyring: apt has checked the files against the signed archive.
  dpkg-source --no-copy -x "$dir"/download/lammps_*.dsc "$dir/src"
}

build_lammps() {
  local dir=$cache/lammps
  nice cmake -S "$dir/src/cmake" -B "$dir/build" "${lammps_flags[@]}" > "$dir/configure.log"
  nice cmake --build "$dir/build" -j"$jobs" --target lmp
  "$dir/build/lmp" -h > "$dir/lmp-help.txt"
  grep -A3 "^Installed packages" "$dir/lmp-help.txt" | grep -qw PLUGIN
  rm -rf "$dir/src" "$dir/download"   # the build tree is all the lmp needs (its RUNPATH)
}

configure_project() {
  cmake -S "$root" -B "$cache/microimpact" -DCMAKE_BUILD_TYPE= -DMICROIMPACT_WITH_LAMMPS=ON \
        -DMICROIMPACT_LMP_WITH_PLUGIN="$lmp" > "$cache/microimpact-configure.log"
}

build_project() {
  nice cmake --build "$cache/microimpact" -j"$jobs" \
       --target microimpact microimpactplugin lmp_plugin_loader lmp_microimpact
}

run_tests() { (cd "$cache/microimpact" && ctest --output-on-failure --no-tests=error "${ctest_args[@]}"); }

SECONDS=0
timed "install-deps.sh" "$root/scripts/install-deps.sh"
lmp=$cache/lammps/build/lmp
want="lammps $(lammps_version): ${lammps_flags[*]}"
if [[ -x $lmp && "$(cat "$cache/lammps/built-from" 2>/dev/null)" == "$want" ]]; then
  echo "== lmp with PLUGIN: reused $lmp ($want)" | tee -a "$timing"
else
  timed "LAMMPS source package" get_lammps_source
  timed "LAMMPS build (lmp with PLUGIN)" build_lammps
  echo "$want" > "$cache/lammps/built-from"
fi
timed "configure microimpact" configure_project
timed "build microimpact (lammps targets)" build_project
timed "ctest ${ctest_args[*]}" run_tests
echo "total: $SECONDS s wall" >> "$timing"
echo "== summary ($timing)"
cat "$timing"
