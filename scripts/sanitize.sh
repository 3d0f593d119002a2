#!/usr/bin/env bash
# The ASan+UBSan check: builds silclip_core, the command line and the CPU tests with
# -fsanitize=address,undefined -fno-sanitize-recover=undefined (SILCLIP_SANITIZE=ON) in their
# own build folder, runs the CPU tests (ctest -L cpu: no GL), then a short fuzz pass
# (scripts/fuzz.sh, N seconds per target).
#
#   scripts/sanitize.sh [FUZZ_SECONDS_PER_TARGET]          (default 60; 0 skips the fuzz pass)
#
# Environment: SANITIZE_BUILD (default build-sanitize), SANITIZE_JOBS (default 2),
# SANITIZE_CXX (default g++; clang++ works too), SANITIZE_TESTS (a ctest -R regex: only those CPU
# tests, e.g. 'Hostile|Read|Mesh'), FUZZ_BUILD (default build-fuzz).
# Prints the time of each part and the total; exits non-zero when any part fails.
set -euo pipefail

FUZZ_SECONDS="${1:-60}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${SANITIZE_BUILD:-$ROOT/build-sanitize}"
JOBS="${SANITIZE_JOBS:-2}"
CXX_BIN="${SANITIZE_CXX:-g++}"
CC_BIN="gcc"
[[ "$CXX_BIN" == *clang* ]] && CC_BIN="${CXX_BIN/clang++/clang}"

t0=$(date +%s)
mkdir -p "$BUILD"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CXX_BIN" \
  -DCMAKE_C_COMPILER="$CC_BIN" "${launcher[@]}" -DSILCLIP_SANITIZE=ON -DSILCLIP_BENCHMARKS=OFF \
  >"$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log" >&2; exit 1; }
cmake --build "$BUILD" -j"$JOBS" --target silclip silclip_tests
t1=$(date +%s)
echo "sanitize.sh: build $((t1 - t0)) s" >&2

# Leak checking is off: the tests' death tests and the command line's exits by exception leave
# reachable memory that is not a leak; every other finding stops the run.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=0:abort_on_error=1:strict_string_checks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
ctest --test-dir "$BUILD" -L cpu ${SANITIZE_TESTS:+-R "$SANITIZE_TESTS"} -j"$JOBS" --output-on-failure --timeout 600 >"$BUILD/ctest.log" 2>&1 || status=1
t2=$(date +%s)
grep -E "tests passed|tests failed" "$BUILD/ctest.log" >&2 || tail -20 "$BUILD/ctest.log" >&2
[ $status -ne 0 ] && grep -E "^\s+[0-9]+ - .*\((Failed|Timeout|SEGFAULT|Subprocess aborted)\)" "$BUILD/ctest.log" >&2 || true
echo "sanitize.sh: CPU tests $((t2 - t1)) s (log: $BUILD/ctest.log)" >&2

if [ "$FUZZ_SECONDS" != "0" ]; then
  "$ROOT/scripts/fuzz.sh" "$FUZZ_SECONDS" || status=1
fi
t3=$(date +%s)
[ "$FUZZ_SECONDS" != "0" ] && echo "sanitize.sh: fuzz pass $((t3 - t2)) s" >&2
echo "sanitize.sh: total $((t3 - t0)) s, status $status" >&2
exit $status
