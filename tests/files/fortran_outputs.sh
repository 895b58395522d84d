#!/bin/sh
# The Fortran reference's outputs, as the C++ program's (output_identity.sh, stdout_in_place.sh):
# OUT or TRACE onto the deck, or onto each other, however named (the same name, ./, sub/..,
# a hard link, a symbolic link), are refused with exit status 2 and the deck stays as it was;
# /dev/stdout and /proc/self/fd/3 behind `>>` are appended to, never truncated.
#   fortran_outputs.sh MICROIMPACT_F90 COR_DECK TRAJ_DECK WORK
set -u
f90=$1 cor=$2 traj=$3 work=$4
status=0
rm -rf "$work" && mkdir -p "$work/sub" || exit 1
cd "$work" || exit 1
cp "$cor" d.nml && cp "$cor" keep.nml && cp "$traj" t.nml || exit 1
ln d.nml hard.nml && ln -s d.nml soft.nml || exit 1
fail() {
    echo "FAIL: $*"
    status=1
}
# refused EXPECTED_REGEX ARGS...: exit status 2, the message, the deck unchanged
refused() {
    regex=$1
    shift
    "$f90" "$@" >out.txt 2>err.txt
    rc=$?
    [ $rc -eq 2 ] || fail "$*: exit status $rc, expected 2"
    grep -q -e "$regex" err.txt || fail "$*: $(cat err.txt)"
    cmp -s d.nml keep.nml || { fail "$*: the deck was overwritten"; cp keep.nml d.nml; }
}
deck_msg='is the deck d.nml: an output never replaces an input$'
for out in d.nml ./d.nml sub/../d.nml hard.nml soft.nml "$work/d.nml"; do
    refused "^microimpact_f90: error: OUT $out $deck_msg" sweep d.nml "$out"
done
refused "^microimpact_f90: error: OUT ./d.nml $deck_msg" thresholds d.nml ./d.nml
refused "^microimpact_f90: error: TRACE t.nml is the deck t.nml: an output never replaces an input$" run t.nml 1 r.txt t.nml
refused "^microimpact_f90: error: OUT r.txt and TRACE ./r.txt are the same file: give one of them another name$" \
    run t.nml 1 r.txt ./r.txt
refused "^microimpact_f90: error: OUT sub/r.txt and TRACE sub/../sub/r.txt are the same file" \
    run t.nml 1 sub/r.txt sub/../sub/r.txt
[ -e r.txt ] || [ -e sub/r.txt ] && fail "a refused run left an output"

# sweep DECK /dev/stdout >> log: the old line stays first, the table follows, same inode.
echo "old line" >log.txt
inode=$(stat -c %i log.txt)
"$f90" sweep d.nml /dev/stdout >>log.txt 2>err.txt || fail "sweep /dev/stdout: $(cat err.txt)"
[ "$(head -n 1 log.txt)" = "old line" ] || fail "log.txt lost its first line: $(head -n 2 log.txt)"
sed -n 2p log.txt | grep -q '^# microimpact_f90 sweep' || fail "log.txt: no sweep after the old line"
[ "$(stat -c %i log.txt)" = "$inode" ] || fail "log.txt was replaced (another inode)"
# run DECK - /proc/self/fd/3 3>> fd3.txt: appended through the descriptor.
echo "old line" >fd3.txt
"$f90" run t.nml - /proc/self/fd/3 3>>fd3.txt 2>err.txt || fail "run /proc/self/fd/3: $(cat err.txt)"
[ "$(head -n 1 fd3.txt)" = "old line" ] && sed -n 2p fd3.txt | grep -q '^# microimpact_f90 run' ||
    fail "/proc/self/fd/3 3>> fd3.txt: $(head -n 3 fd3.txt)"
# run DECK - /dev/stdout /dev/stdout > t.txt: the trace, then the report, both kept.
"$f90" run t.nml - /dev/stdout /dev/stdout >both.txt 2>err.txt || fail "run to /dev/stdout twice: $(cat err.txt)"
[ "$(grep -c '^# microimpact_f90 trace' both.txt)" -eq 1 ] || fail "both.txt: no trace"
[ "$(grep -c '^# microimpact_f90 run' both.txt)" -eq 1 ] || fail "both.txt: the report was lost"
[ $status -eq 0 ] && echo "ok: outputs on the deck or on each other refused; descriptors appended to"
exit $status
