#!/bin/sh
# A signal while `microimpact reproduce` waits for gnuplot leaves no temporary folder in
# OUT/figures and no gnuplot running. gnuplot is a stand-in on PATH that notes its process id
# and sleeps; the signal comes once it runs and its folder exists.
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
exec sleep 60
EOF
chmod +x "$work/bin/gnuplot"

(PATH="$work/bin:$PATH" exec env --default-signal=INT "$mi" reproduce --cases "$cases" --out "$work/out" \
    >"$work/out.log" 2>&1) &
pid=$!

tries=0
until [ -s "$work/gnuplot.pids" ] && ls -d "$work/out/figures/".*.tmp-* >/dev/null 2>&1; do
    kill -0 "$pid" 2>/dev/null || fail "reproduce ended before the signal: $(cat "$work/out.log")"
    [ $tries -lt 500 ] || fail "gnuplot not started after 10 s"
    sleep 0.02
    tries=$((tries + 1))
done

kill -"$sig" "$pid"
wait "$pid"
rc=$?
pid=
[ "$rc" -eq $((128 + signum)) ] || fail "exit status $rc, expected $((128 + signum)); $(cat "$work/out.log")"
left=$(ls -d "$work/out/figures/".*.tmp-* 2>/dev/null)
[ -z "$left" ] || fail "temporary folders left: $left"
for g in $(cat "$work/gnuplot.pids"); do
    kill -0 "$g" 2>/dev/null && fail "gnuplot $g still running"
done
echo "SIG$sig during gnuplot: exit status $rc, no temporary folder, no gnuplot left"
