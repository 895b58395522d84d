#!/bin/sh
# A set of files is one result: `scatter`, `fit` and `reproduce --out DIR` over the set of
# an earlier run, killed at KILLS seeded random moments (SIGTERM, and SIGKILL every third
# time), leave DIR as either the whole old set or the whole new one, never a mix; SIGTERM
# leaves no staging directory beside DIR. The moments are drawn between 0 and the duration of
# one whole run, measured first, so that the check does not depend on the machine's speed:
# every outcome, old or new, is checked. Then `--no-figures` over a set with figures keeps no
# old figure, a file of the user's in DIR is kept, and a directory of the user's is refused.
#   kill_set.sh MICROIMPACT WORK COMMAND KILLS INPUT   (INPUT: the CASE of scatter, the
#   CASES_DIR of reproduce, the directory of start.toml and data.csv for fit)
set -u
mi=$1 work=$2 what=$3 kills=$4 input=$5
status=0
fail() {
    echo "FAIL: $*"
    status=1
}
rm -rf "$work" && mkdir -p "$work" || exit 1
# Figures would need gnuplot: the numbers are the set here (the figures' scripts are in it).
run() {  # (run SEED DIR): the command, with a different result for each seed, in a subshell
    case $what in
        scatter) exec "$mi" scatter "$input" --vary damping=uniform:0.1:0.4 --samples 20 --seed "$1" --jobs 1 \
                     --no-figures --out "$2" ;;
        reproduce) exec "$mi" reproduce --cases "$input" --jobs 1 --no-figures --out "$2" ;;
        fit) exec "$mi" fit "$input/start.toml" --data "$input/data.csv" --free yield_strength,damping --starts 2 \
                 --seed "$1" --jobs 1 --no-figures --out "$2" ;;
    esac
}
# A listing of a set: every file with its checksum (provenance lines hold no time).
listing() { (cd "$1" && find . -type f | sort | xargs md5sum); }

(run 1 "$work/old") >/dev/null 2>&1 || { echo "FAIL: the first run"; exit 1; }
if [ "$what" = reproduce ]; then
    # reproduce has no seed: the "new" set is told apart by a changed case file.
    cp -r "$input" "$work/cases" && sed -i 's/^v_max = 1$/v_max = 2/' "$work/cases/cor_elastic_d000.toml"
    input=$work/cases
fi
start=$(date +%s%N)
(run 2 "$work/new") >/dev/null 2>&1 || { echo "FAIL: the second run"; exit 1; }
duration=$((($(date +%s%N) - start) / 1000))  # microseconds
listing "$work/old" >"$work/old.list"
listing "$work/new" >"$work/new.list"
cmp -s "$work/old.list" "$work/new.list" && { echo "FAIL: the two sets are the same"; exit 1; }

seed=12345 old=0 new=0
i=0
while [ $i -lt "$kills" ]; do
    i=$((i + 1))
    seed=$(((seed * 1103515245 + 12345) % 2147483648))
    delay=$((seed % (duration + 1)))
    sig=TERM
    [ $((i % 3)) -eq 0 ] && sig=KILL
    rm -rf "$work/dir" "$work"/.dir.tmp-* && cp -r "$work/old" "$work/dir"
    (run 2 "$work/dir") >/dev/null 2>&1 &
    pid=$!  # microimpact itself (run execs it)
    sleep "$(printf '%d.%06d' $((delay / 1000000)) $((delay % 1000000)))"
    kill -$sig $pid 2>/dev/null
    wait $pid
    pid=
    listing "$work/dir" >"$work/dir.list"
    if cmp -s "$work/dir.list" "$work/old.list"; then
        old=$((old + 1))
    elif cmp -s "$work/dir.list" "$work/new.list"; then
        new=$((new + 1))
    else
        fail "kill $i (SIG$sig after ${delay} us): a mixed set: $(diff "$work/old.list" "$work/dir.list" | head -5)"
    fi
    if [ $sig = TERM ] && ls -d "$work"/.dir.tmp-* >/dev/null 2>&1; then
        fail "kill $i (SIGTERM): a staging directory is left: $(ls -d "$work"/.dir.tmp-*)"
    fi
done
rm -rf "$work"/.dir.tmp-*  # what the last SIGKILL left
echo "$kills kills: $old left the old set, $new the new set, none a mix"

# --no-figures over a set with figures: the old figures go; a file of the user's stays.
rm -rf "$work/dir" && cp -r "$work/old" "$work/dir"
case $what in
    scatter) stale=$work/dir/scatter.png ;;
    reproduce) stale=$work/dir/figures/fig3b.png ;;
    fit) stale=$work/dir/fit.png ;;
esac
echo "old image" >"$stale" && echo "mine" >"$work/dir/notes.txt"
(run 2 "$work/dir") >/dev/null 2>"$work/err" || fail "--no-figures over an old set: $(cat "$work/err")"
[ -e "$stale" ] && fail "--no-figures kept the old $stale"
[ "$(cat "$work/dir/notes.txt" 2>/dev/null)" = mine ] || fail "notes.txt of the user was not kept"
rm "$work/dir/notes.txt"
listing "$work/dir" | cmp -s - "$work/new.list" || fail "--no-figures: not the new set"
ls -d "$work"/.dir.tmp-* >/dev/null 2>&1 && fail "a staging directory is left after a whole run"
mkdir "$work/dir/mine"
(run 2 "$work/dir") >/dev/null 2>"$work/err"
rc=$?
grep -q "^microimpact: error: $work/dir: cannot create the directory: mine is not an output of this command and a directory" "$work/err" &&
    [ $rc -eq 2 ] && [ -d "$work/dir/mine" ] || fail "a directory of the user's: exit status $rc, $(cat "$work/err")"
exit $status
