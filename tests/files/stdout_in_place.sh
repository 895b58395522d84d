#!/bin/sh
# An output on one of the process's descriptors is written through it, in place: behind `>>`
# it appends (the file is neither replaced nor truncated), behind `>` it follows what is
# already written, and the report that goes to the same stdout afterwards is kept.
#   stdout_in_place.sh MICROIMPACT CASE WORK
set -u
mi=$1 case_file=$2 work=$3
status=0
rm -rf "$work" && mkdir -p "$work" || exit 1
fail() {
    echo "FAIL: $*"
    status=1
}
lines() { grep -c -e "$1" "$2"; }

# sweep --out /dev/stdout >> log: the old line stays first, the sweep follows, same inode.
echo "old line" >"$work/log.txt"
inode=$(stat -c %i "$work/log.txt")
"$mi" sweep "$case_file" --out /dev/stdout >>"$work/log.txt" 2>"$work/err" || fail "sweep: $(cat "$work/err")"
[ "$(head -n 1 "$work/log.txt")" = "old line" ] || fail "log.txt lost its first line: $(head -n 2 "$work/log.txt")"
[ "$(sed -n 2p "$work/log.txt")" = "# microimpact sweep" ] || fail "log.txt: no sweep after the old line"
[ "$(stat -c %i "$work/log.txt")" = "$inode" ] || fail "log.txt was replaced (another inode)"

# The same through /proc/self/fd/3 and /dev/fd/3 opened by the shell for appending.
for path in /proc/self/fd/3 /dev/fd/3; do
    echo "old line" >"$work/fd3.txt"
    "$mi" deck "$case_file" --out "$path" 3>>"$work/fd3.txt" 2>"$work/err" || fail "deck --out $path: $(cat "$work/err")"
    [ "$(head -n 1 "$work/fd3.txt")" = "old line" ] && sed -n 2p "$work/fd3.txt" | grep -q '^! generated from .* by microimpact deck'  ||
        fail "--out $path 3>> fd3.txt: $(head -n 3 "$work/fd3.txt")"
done

# run --trace /dev/stdout > t.txt: the trace, then the report, both kept.
"$mi" run "$case_file" --v0 1 --trace /dev/stdout >"$work/t.txt" 2>"$work/err" || fail "run: $(cat "$work/err")"
[ "$(lines '^# microimpact run (trace)' "$work/t.txt")" -eq 1 ] || fail "t.txt: no trace"
[ "$(lines '^microimpact run: ' "$work/t.txt")" -eq 1 ] || fail "t.txt: the report was lost"
tail -n 1 "$work/t.txt" | grep -q '^  W_adhesion' || fail "t.txt: the report is not whole at the end"
[ $status -eq 0 ] && echo "ok: /dev/stdout behind >> and >, /proc/self/fd/3 and /dev/fd/3 behind 3>>, written in place"
exit $status
