#!/bin/sh
# A deliberately wrong port must fail the physical tier: a copy of the sources with the C++
# Tsuji damping exponent d^0.25 changed to d^0.5, its COR curves compared with the committed
# Fortran reference outputs. The damped curve must fail; the undamped one, where the damping
# term is zero, must still pass (so the failure is the exponent, not the build).
#   wrong_port.sh SOURCE_DIR WORK_DIR MICROIMPACT_COMPARE
set -u
src=$1 work=$2 compare=$3
copy=$work/src
rm -rf "$copy" && mkdir -p "$copy" || exit 1
# Everything but git and build trees (add_subdirectory needs every directory that exists).
for entry in "$src"/*; do
    case ${entry##*/} in build | build-* | results) continue ;; esac
    cp -R "$entry" "$copy/" || exit 1
done
header=$copy/cpp/kernels/include/microimpact/kernels/tsuji_damping.hpp
if [ "$(grep -c 'std::sqrt(std::sqrt(d))' "$header")" != 1 ]; then
    echo "FAIL: cannot make the wrong port: std::sqrt(std::sqrt(d)) is not in $header once"
    exit 1
fi
sed -i 's/std::sqrt(std::sqrt(d))/std::sqrt(d)/' "$header"
log=$work/build.log
if ! cmake -S "$copy" -B "$work/build" -DCMAKE_BUILD_TYPE= -DMICROIMPACT_WITH_FORTRAN=OFF >"$log" 2>&1 ||
   ! cmake --build "$work/build" -j2 --target microimpact >>"$log" 2>&1; then
    tail -n 40 "$log"
    echo "FAIL: the wrong port does not build (log: $log)"
    exit 1
fi
status=0
# expect CASE EXIT_STATUS: the physical tier's verdict on the wrong port's curve of CASE.
expect() {
    "$work/build/bin/microimpact" sweep "$src/cases/$1.toml" --out "$work/$1.csv" 2>/dev/null || {
        echo "FAIL: the wrong port's sweep of $1"; status=1; return; }
    "$compare" --physical --quiet --thresholds "$src/tests/reference/$1.thresholds.txt" \
        "$src/tests/reference/$1.txt" "$work/$1.csv" >"$work/$1.report"
    rc=$?
    tail -n 1 "$work/$1.report"
    if [ "$rc" != "$2" ]; then
        cat "$work/$1.report"
        echo "FAIL: $1: physical tier exit status $rc, expected $2"
        status=1
    fi
}
expect cor_pf500_d035 1
expect cor_pf500_d000 0
exit $status
