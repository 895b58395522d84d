#!/bin/sh
# The strict cross-validation (ctest -L xval) of a second compiler pair, in a build of its own
# that makes only what xval needs, and the Fortran's own tests (bad decks, write errors) with
# that Fortran compiler. Skipped (exit status 77) where a compiler is missing.
#   pair_xval.sh SOURCE_DIR BUILD_DIR FC CXX CC
set -u
src=$1 bin=$2 fc=$3 cxx=$4 cc=$5
for tool in "$fc" "$cxx" "$cc"; do
    if ! command -v "$tool" >/dev/null 2>&1; then
        echo "SKIP: $tool not found (scripts/install-deps.sh installs clang-19 and flang-19)"
        exit 77
    fi
done
mkdir -p "$bin" || exit 1
log=$bin/toolchain-build.log
start=$(date +%s)
if ! cmake -S "$src" -B "$bin" -DCMAKE_BUILD_TYPE= -DCMAKE_Fortran_COMPILER="$fc" \
       -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" >"$log" 2>&1 ||
   ! cmake --build "$bin" -j2 --target microimpact microimpact_f90 microimpact-compare fortran_decks \
       >>"$log" 2>&1; then
    tail -n 40 "$log"
    echo "FAIL: the $fc + $cxx build (log: $log)"
    exit 1
fi
grep "microimpact: floating-point flags" "$log"
built=$(date +%s)
cd "$bin" || exit 1
status=0
ctest -L xval -j2 --output-on-failure || status=1
# The Fortran's own checks with this compiler too: bad decks, write errors (tests/fortran, tests/files).
ctest -L fortran -j2 --output-on-failure || status=1
ctest -R '^files[.](fortran_|full_disk)' -j2 --output-on-failure || status=1
echo "$fc + $cxx: build $((built - start)) s, tests $(( $(date +%s) - built )) s (wall)"
exit $status
