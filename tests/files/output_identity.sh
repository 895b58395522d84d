#!/bin/sh
# Two outputs on one file, or an output on an input, are refused before anything runs (exit
# status 2, one line naming both), however the names are spelt: relative in the working
# directory, `./`-prefixed, through a symbolic link (dangling or not), a hard link. Nothing is
# written, the inputs are untouched. gnuplot is a stand-in: the refusal comes before drawing.
#   output_identity.sh MICROIMPACT CASE DATA WORK   (CASE: a fast case; DATA: COR data)
set -u
mi=$1 case_src=$2 data_src=$3 work=$4
status=0
rm -rf "$work" && mkdir -p "$work/bin" || exit 1
printf '#!/bin/sh\nexit 1\n' >"$work/bin/gnuplot" && chmod +x "$work/bin/gnuplot"
PATH="$work/bin:$PATH"
export PATH

# refused REGEX COMMAND...: run in an empty directory (but case.toml and data.csv, and what
# the caller made there), expect exit 2, the message, no new file, the inputs as they were.
refused() {
    regex=$1
    shift
    before=$(cd "$work/d" && ls -A | sort | tr '\n' ' ')
    (cd "$work/d" && "$mi" "$@") >/dev/null 2>"$work/err"
    rc=$?
    after=$(cd "$work/d" && ls -A | sort | tr '\n' ' ')
    if [ "$rc" -ne 2 ] || ! grep -Eq "^microimpact: error: $regex\$" "$work/err" || [ "$(wc -l <"$work/err")" -ne 1 ] ||
        [ "$before" != "$after" ] || ! cmp -s "$work/d/case.toml" "$case_src" || ! cmp -s "$work/d/data.csv" "$data_src"; then
        echo "FAIL: $*: exit status $rc, stderr: $(cat "$work/err"); files before: $before, after: $after"
        status=1
    else
        echo "ok: $*: $(cat "$work/err")"
    fi
}
fresh() {
    rm -rf "$work/d" && mkdir "$work/d" && cp "$case_src" "$work/d/case.toml" && cp "$data_src" "$work/d/data.csv"
}

fresh
refused "--out a.csv and a.csv \(the numbers of --plot a.png\) are the same file: give one of them another name" \
    sweep case.toml --out a.csv --plot a.png
refused "--out ./a.csv and a.csv \(the numbers of --plot a.png\) are the same file: give one of them another name" \
    sweep case.toml --out ./a.csv --plot a.png
refused "--out a.gp and \./a.gp \(the script of --plot \./a.svg\) are the same file: give one of them another name" \
    thresholds case.toml --out a.gp --plot ./a.svg
refused "--out a.marks.csv and a.marks.csv \(the thresholds of --plot a.png\) are the same file: give one of them another name" \
    thresholds case.toml --out a.marks.csv --plot a.png
refused "--out a.png and --plot a.png are the same file: give one of them another name" \
    sweep case.toml --out a.png --plot a.png
mkdir "$work/d/sub"
refused "--out sub/../a.csv and a.csv \(the numbers of --plot a.png\) are the same file: give one of them another name" \
    sweep case.toml --out sub/../a.csv --plot a.png
rmdir "$work/d/sub"
refused "--trace x.csv and --out x.csv are the same file: give one of them another name" \
    run case.toml --v0 1 --trace x.csv --out x.csv
refused "--trace x.csv and --out \./x.csv are the same file: give one of them another name" \
    run case.toml --v0 1 --trace x.csv --out ./x.csv
ln -s a.csv "$work/d/link.csv"  # dangling: both would create a.csv
refused "--out link.csv and a.csv \(the numbers of --plot a.png\) are the same file: give one of them another name" \
    sweep case.toml --out link.csv --plot a.png
echo old >"$work/d/a.csv" && ln "$work/d/a.csv" "$work/d/hard.csv"
refused "--out hard.csv and a.csv \(the numbers of --plot a.png\) are the same file: give one of them another name" \
    sweep case.toml --out hard.csv --plot a.png
[ "$(cat "$work/d/a.csv")" = old ] || { echo "FAIL: a.csv changed"; status=1; }

# An output never replaces an input.
fresh
refused "--out case.toml is the case file case.toml: an output never replaces an input" sweep case.toml --out case.toml
refused "--out \./case.toml is the case file case.toml: an output never replaces an input" deck case.toml --out ./case.toml
refused "--trace case.toml is the case file case.toml: an output never replaces an input" \
    run case.toml --v0 1 --trace case.toml
ln "$work/d/case.toml" "$work/d/same.toml"
refused "--out same.toml is the case file case.toml: an output never replaces an input" \
    thresholds case.toml --out same.toml
printf '0.5\n1\n' >"$work/d/a.csv"
refused "a.csv \(the numbers of --plot a.png\) is the --v0-list file a.csv: an output never replaces an input" \
    sweep case.toml --v0-list a.csv --plot a.png
rm "$work/d/same.toml"
mkdir "$work/d/fit" && cp "$data_src" "$work/d/fit/fit.csv"
refused "--out fit \(fit/fit.csv\) is the --data file fit/fit.csv: an output never replaces an input" \
    fit case.toml --data fit/fit.csv --free damping --out fit
ln -s fit "$work/d/fitlink"
refused "--out fitlink \(fitlink/fit.csv\) is the --data file fit/fit.csv: an output never replaces an input" \
    fit case.toml --data fit/fit.csv --free damping --out fitlink
cmp -s "$work/d/fit/fit.csv" "$data_src" || { echo "FAIL: fit/fit.csv changed"; status=1; }
cp "$case_src" "$work/d/fit/samples.csv"
refused "--out fit \(fit/samples.csv\) is the case file fit/samples.csv: an output never replaces an input" \
    scatter fit/samples.csv --vary damping=uniform:0.1:0.2 --samples 3 --seed 1 --out fit

# Not a clash: two names of distinct files, and streams written in place.
fresh
(cd "$work/d" && "$mi" run case.toml --v0 1 --trace /dev/stdout --out /dev/stdout >/dev/null 2>"$work/err") ||
    { echo "FAIL: --trace /dev/stdout --out /dev/stdout refused: $(cat "$work/err")"; status=1; }
exit $status
