#!/bin/sh
# A signal during `microimpact run CASE --trace DIR/trace.csv` leaves nothing in DIR: neither
# the trace nor a temporary file. CASE must make a trace far too long to finish (a large
# n_hertz). The run is started, the script waits until the process has a file in DIR open and
# has written to it, checks which kind of temporary that is, sends SIGNAL, and checks the exit
# status (128 + signal), that DIR is empty, and that the size warning came first.
#   kill_during_trace.sh MICROIMPACT CASE DIR SIGNAL MODE
# MODE unnamed: the O_TMPFILE file (readlink shows "DIR/#inode (deleted)"), any signal incl.
# KILL; MODE named: MICROIMPACT_NO_O_TMPFILE=1 forces the hidden named file that the signal
# handler removes (INT, TERM, HUP).
set -u
mi=$1 case_file=$2 dir=$3 sig=$4 mode=$5
pid=
fail() {
    echo "FAIL: $*" >&2
    [ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
    exit 1
}
case $sig in
    HUP) signum=1 ;; INT) signum=2 ;; KILL) signum=9 ;; TERM) signum=15 ;;
    *) fail "unknown signal $sig" ;;
esac
case $mode in
    unnamed) unset MICROIMPACT_NO_O_TMPFILE ;;
    named) MICROIMPACT_NO_O_TMPFILE=1 && export MICROIMPACT_NO_O_TMPFILE ;;
    *) fail "unknown mode $mode" ;;
esac
rm -rf "$dir" && mkdir -p "$dir" || fail "cannot make $dir"

# A background job of a script starts with SIGINT ignored (and microimpact leaves an ignored
# signal ignored): env restores the default. The file-size limit guards the disk should the
# kill never come.
(ulimit -f 1048576 && exec env --default-signal=INT "$mi" run "$case_file" --trace "$dir/trace.csv" \
    >"$dir.out" 2>"$dir.err") &
pid=$!

# A file in DIR, open in the process, with data written to it: waited for as long as it
# takes (ctest's timeout is the bound), not for a fixed time.
found=
while [ -z "$found" ]; do
    for fd in /proc/$pid/fd/*; do
        target=$(readlink "$fd" 2>/dev/null) || continue
        case $target in
            "$dir"/*)
                pos=$(sed -n 's/^pos:[[:space:]]*//p' "/proc/$pid/fdinfo/${fd##*/}" 2>/dev/null)
                [ "${pos:-0}" -gt 0 ] && found=$target ;;
        esac
    done
    [ -n "$found" ] && break
    kill -0 "$pid" 2>/dev/null || fail "microimpact ended before the signal: $(cat "$dir.err")"
    sleep 0.02
done
case $mode in
    unnamed) case $found in "$dir"/\#*" (deleted)") ;; *) fail "not an unnamed O_TMPFILE file: $found" ;; esac ;;
    named) case $found in "$dir"/.trace.csv.tmp.*) ;; *) fail "not the hidden named file: $found" ;; esac ;;
esac

kill -"$sig" "$pid"
wait "$pid"
rc=$?
pid=
[ "$rc" -eq $((128 + signum)) ] || fail "exit status $rc, expected $((128 + signum)) (SIG$sig); $(cat "$dir.err")"
left=$(ls -A "$dir")
[ -z "$left" ] || fail "left behind in $dir: $left"
grep -q "^microimpact: warning: --trace: about [0-9.]* GB expected" "$dir.err" ||
    fail "no size warning on stderr: $(cat "$dir.err")"
echo "SIG$sig while writing $found: exit status $rc, nothing left in $dir"
