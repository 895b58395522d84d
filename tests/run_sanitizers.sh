#!/bin/sh
# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer.
#
#   tests/run_sanitizers.sh [SOURCE_DIR [BUILD_DIR]]
#
# Configures BUILD_DIR (default: build-sanitize beside the current directory) from SOURCE_DIR
# (default: the checkout this script is in) with MICROIMPACT_SANITIZE=ON and without the
# Fortran reference, builds everything and runs `ctest -L unit` there. Any sanitizer report
# aborts the test that triggered it, so the exit status is non-zero on any finding.
# CTest runs this as `sanitizers.unit` (label "sanitize") when the main build is configured
# with -DMICROIMPACT_SANITIZER_TESTS=ON: `ctest -L sanitize`.
set -eu

source_dir=${1:-$(cd "$(dirname "$0")/.." && pwd)}
build_dir=${2:-$(pwd)/build-sanitize}
jobs=${MICROIMPACT_SANITIZE_JOBS:-2}

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

cmake -S "$source_dir" -B "$build_dir" \
  -DMICROIMPACT_SANITIZE=ON -DMICROIMPACT_WITH_FORTRAN=OFF -DMICROIMPACT_SANITIZER_TESTS=OFF
cmake --build "$build_dir" -j "$jobs"
ctest --test-dir "$build_dir" -L unit -j "$jobs" --output-on-failure
