#!/usr/bin/env bash
# Fuzz the case-file reader and the agreement of the reader with the deck converter, SECONDS
# each (default 60), with libFuzzer under ASan and UBSan, starting from every case file of
# cases/ and tests/ and the dictionary of the language (case_file.dict). Fails if the fuzzer
# finds a crash, a leak, undefined behaviour, a bad error message or a disagreement; the
# reproducer (crash-*) is left in the build dir.
#   fuzz/run_fuzz.sh [SECONDS] [BUILD_DIR] [TARGET...]   (targets: fuzz_case_reader fuzz_case_agreement)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build=${2:-"$root/build-fuzz"}
shift $(( $# < 2 ? $# : 2 ))
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(fuzz_case_reader fuzz_case_agreement)
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER="${CXX:-clang++}" -DCMAKE_C_COMPILER="${CC:-clang}" \
      -DMICROIMPACT_WITH_FORTRAN=OFF -DMICROIMPACT_SANITIZE=ON -DMICROIMPACT_FUZZ=ON >/dev/null
cmake --build "$build" --target "${targets[@]}" -j"$(nproc)" >/dev/null
cd "$build"
for target in "${targets[@]}"; do
  corpus="$build/corpus-$target"
  mkdir -p "$corpus"
  find "$root/cases" "$root/tests" -name '*.toml' -exec cp {} "$corpus"/ \;
  echo "== $target, $seconds s (log: $build/$target.log)"
  if ! ./fuzz/"$target" -max_total_time="$seconds" -max_len=4096 -timeout=5 -print_final_stats=1 \
         -dict="$root/fuzz/case_file.dict" "$corpus" > "$build/$target.log" 2>&1; then
    tail -n 60 "$build/$target.log"
    exit 1
  fi
  grep -E "^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::(number_of_executed_units|new_units_added|peak_rss)" "$build/$target.log"
done
