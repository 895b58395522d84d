#!/bin/sh
# A signal while `microimpact reproduce` waits for gnuplot leaves no OUT (the set is made in
# the staging directory .out.tmp-XXXXXX beside it, which goes too) and no gnuplot running.
# gnuplot is a stand-in on PATH that notes its process id and sleeps; the signal comes once
# it runs and its folder exists.
#   kill_during_gnuplot.sh MICROIMPACT CASES_DIR WORK SIGNAL
set -u
mi=$1 cases=$2 work=$3 sig=$4
pid=
fail() {
    echo "FAIL: $*" >&2
    [ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
    # The stand-ins this test started, should microimpact not have ended them.
    [ -s "$work/gnuplot.pids" ] && kill -KILL $(cat "$work/gnuplot.pids") 2>/dev/null
    exit 1
}
case $sig in INT) signum=2 ;; TERM) signum=15 ;; HUP) signum=1 ;; *) fail "unknown signal $sig" ;; esac
rm -rf "$work" && mkdir -p "$work/bin" || fail "cannot make $work"
cat >"$work/bin/gnuplot" <<EOF
#!/bin/sh
echo \$\$ >>"$work/gnuplot.pids"
exec sleep 100000  # until killed: never ends on its own before the signal
EOF
chmod +x "$work/bin/gnuplot"

(PATH="$work/bin:$PATH" exec env --default-signal=INT "$mi" reproduce --cases "$cases" --out "$work/out" \
    >"$work/out.log" 2>&1) &
pid=$!

# Waits for the event itself, however long it takes (ctest's timeout is the bound).
until [ -s "$work/gnuplot.pids" ] && ls -d "$work/".out.tmp-*/figures/.*.tmp-* >/dev/null 2>&1; do
    kill -0 "$pid" 2>/dev/null || fail "reproduce ended before the signal: $(cat "$work/out.log")"
    sleep 0.02
done

kill -"$sig" "$pid"
wait "$pid"
rc=$?
pid=
[ "$rc" -eq $((128 + signum)) ] || fail "exit status $rc, expected $((128 + signum)); $(cat "$work/out.log")"
left=$(ls -d "$work"/.out.tmp-* "$work/out" 2>/dev/null)
[ -z "$left" ] || fail "left behind: $left"
for g in $(cat "$work/gnuplot.pids"); do
    kill -0 "$g" 2>/dev/null && fail "gnuplot $g still running"
done
echo "SIG$sig during gnuplot: exit status $rc, no OUT, no staging directory, no gnuplot left"
