#!/bin/sh
# A full disk, not a device: a 16 KiB tmpfs mounted for the test (root only; skipped, exit
# status 77, where mounting is not allowed). Each output below is larger than the disk; both
# programs must exit with status 2 and the one-line message "PATH: cannot write: No space left
# on device", and leave the disk empty (no partial file, no temporary).
# A set of files (scatter, fit --out DIR) on a full disk leaves nothing of the set either, and
# the message names the cause, also when it is gnuplot's image that does not fit.
#   full_disk.sh MICROIMPACT MICROIMPACT_F90|- CASES_DIR DECKS_DIR WORK FIT_EXAMPLE_DIR
set -u
mi=$1 f90=$2 cases=$3 decks=$4 work=$5 fit=$6
disk=$work/disk
mkdir -p "$disk" || exit 1
mountpoint -q "$disk" && umount "$disk"
if ! mount -t tmpfs -o size=16k tmpfs "$disk" 2>/dev/null; then
    echo "SKIP: cannot mount a tmpfs here (needs root)"
    exit 77
fi
trap 'umount "$disk"' EXIT
trap 'exit 1' INT TERM
status=0

# expect PROGRAM_NAME FILE_NAMED_IN_THE_MESSAGE COMMAND...
expect() {
    name=$1 file=$2
    shift 2
    "$@" >/dev/null 2>"$work/err"
    rc=$?
    err=$(cat "$work/err")
    left=$(ls -A "$disk")
    want="$name: error: $disk/$file: cannot write: No space left on device"
    if [ "$rc" -ne 2 ] || [ "$err" != "$want" ] || [ -n "$left" ]; then
        echo "FAIL: $*: exit status $rc, stderr '$err' (expected 2, '$want'), left: '$left'"
        status=1
    else
        echo "ok: $*: $err"
    fi
    rm -rf "${disk:?}"/* "$disk"/.[!.]* 2>/dev/null
}

expect microimpact trace.csv "$mi" run "$cases/traj_pf500_d000_v1.toml" --trace "$disk/trace.csv"
expect microimpact sweep.csv "$mi" sweep "$cases/cor_elastic_d000.toml" --out "$disk/sweep.csv" --jobs 2
expect microimpact sweep.csv env MICROIMPACT_NO_O_TMPFILE=1 \
    "$mi" sweep "$cases/cor_elastic_d000.toml" --out "$disk/sweep.csv" --jobs 2
if [ "$f90" != "-" ]; then
    expect microimpact_f90 trace.txt "$f90" run "$decks/traj_pf500_d000_v1.nml" - "$disk/run.txt" "$disk/trace.txt"
    expect microimpact_f90 sweep.txt "$f90" sweep "$decks/cor_elastic_d000.nml" "$disk/sweep.txt"
fi
expect microimpact set/bands.csv "$mi" scatter "$cases/cor_elastic_d000.toml" --vary damping=uniform:0:0.2 \
    --samples 20 --seed 1 --no-figures --out "$disk/set"
if command -v gnuplot >/dev/null; then
    # 48 KiB: the fit's tables fit (about 32 KB), its images do not.
    mount -o remount,size=48k "$disk" || exit 1
    expect microimpact fit/fit.svg "$mi" fit "$fit/start.toml" --data "$fit/data.csv" --free yield_strength,damping \
        --starts 2 --out "$disk/fit"
fi
exit $status
