#!/usr/bin/env bash
# Fuzz the case-file reader for SECONDS (default 60) with libFuzzer under ASan and UBSan,
# starting from the paper's cases. Fails if the fuzzer finds a crash, a leak, undefined
# behaviour or a bad error message; the reproducer is left in the build dir.
#   fuzz/run_fuzz.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
build=${2:-"$root/build-fuzz"}
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
      -DMICROIMPACT_WITH_FORTRAN=OFF -DMICROIMPACT_SANITIZE=ON -DMICROIMPACT_FUZZ=ON >/dev/null
cmake --build "$build" --target fuzz_case_reader -j"$(nproc)" >/dev/null
corpus="$build/fuzz-corpus"
mkdir -p "$corpus"
cp "$root"/cases/*.toml "$corpus"/
cd "$build"
./fuzz/fuzz_case_reader -max_total_time="$seconds" -max_len=4096 -timeout=5 \
    -print_final_stats=1 "$corpus" 2>&1 | tail -n 25
