#!/usr/bin/env bash
# CI's hostile-input job (.ci/run runs it after the normal build and tests): ONE clang build with
# ASan+UBSan and libFuzzer's coverage (SILCLIP_FUZZ=ON) serves both halves, so silclip_core is
# compiled once:
#   1. every CPU test (ctest -L cpu: the library, the command line, the hostile-input tests —
#      every crash and hang found so far, each as a generated input) under the sanitizers;
#   2. each libFuzzer target from the seed corpus in tests/fuzz_corpus/, two targets at a time
#      (one a core; each target is one process): FUZZ_RUNS inputs (default 100000) from seed
#      FUZZ_SEED (default 20001), at most SECONDS each.
#
#   scripts/ci-hostile.sh [SECONDS_PER_TARGET]        (default 60; 0 skips the fuzz pass)
#
# Environment: HOSTILE_BUILD (default build-hostile), HOSTILE_JOBS (default 2), HOSTILE_TESTS (a
# ctest -R regex: only the matching CPU tests, e.g. '^(Hostile|Read)' for a quick look). Prints the time of each part; exits non-zero when a
# test fails or a target finds something (its input is left in HOSTILE_BUILD/findings/TARGET).
# The full sanitizer check (every CPU test, 60 s a target) is scripts/sanitize.sh.
set -euo pipefail

SECONDS_PER_TARGET="${1:-60}"
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${HOSTILE_BUILD:-$ROOT/build-hostile}"
JOBS="${HOSTILE_JOBS:-2}"
TESTS="${HOSTILE_TESTS:-}"
TARGETS=(obj ply off stl gltf glb load_mesh cache_entry)

if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "ci-hostile: clang and libFuzzer's runtime are needed: apt-get install clang libclang-rt-14-dev" >&2
  exit 2
fi

t0=$(date +%s)
mkdir -p "$BUILD"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
# Release (-O2) with the sanitizers' -g: the optimiser's view of undefined behaviour is the one
# that matters, and the stacks still name lines.
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  "${launcher[@]}" -DSILCLIP_FUZZ=ON -DSILCLIP_BENCHMARKS=OFF >"$BUILD/configure.log" 2>&1 ||
  { cat "$BUILD/configure.log" >&2; exit 1; }
fuzz_targets=()
for t in "${TARGETS[@]}"; do fuzz_targets+=("fuzz_$t"); done
cmake --build "$BUILD" -j"$JOBS" --target silclip silclip_tests "${fuzz_targets[@]}" >"$BUILD/build.log" 2>&1 ||
  { tail -40 "$BUILD/build.log" >&2; exit 1; }
t1=$(date +%s)
echo "ci-hostile: build $((t1 - t0)) s" >&2

# Leak checking is off for the tests: death tests and the command line's exits by exception
# leave reachable memory that is not a leak. Every other finding stops the run.
status=0
(
  export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  ctest --test-dir "$BUILD" -L cpu ${TESTS:+-R "$TESTS"} -j"$JOBS" --output-on-failure --timeout 600 >"$BUILD/ctest.log" 2>&1
) || status=1
t2=$(date +%s)
grep -E "tests passed|tests failed" "$BUILD/ctest.log" >&2 || tail -20 "$BUILD/ctest.log" >&2
[ $status -ne 0 ] && { grep -E "\((Failed|Timeout|SEGFAULT|Subprocess aborted)\)" "$BUILD/ctest.log" >&2 || true; }
echo "ci-hostile: CPU tests under ASan+UBSan $((t2 - t1)) s" >&2

if [ "$SECONDS_PER_TARGET" != "0" ]; then
  # Two lanes of about equal length; each lane's fuzz.sh reports its targets and fails on a finding.
  # A gate must be reproducible: a fixed seed and input count (40–55 s a target here, the time
  # a cap), so a failing run is rerun with the same command; open-ended fuzzing is fuzz.sh's.
  export FUZZ_PREBUILT=1 FUZZ_BUILD="$BUILD" FUZZ_SEED="${FUZZ_SEED:-20001}" FUZZ_RUNS="${FUZZ_RUNS:-100000}"
  "$ROOT/scripts/fuzz.sh" "$SECONDS_PER_TARGET" obj off gltf load_mesh & lane=$!
  "$ROOT/scripts/fuzz.sh" "$SECONDS_PER_TARGET" ply stl glb cache_entry || status=1
  wait "$lane" || status=1
fi
t3=$(date +%s)
echo "ci-hostile: fuzz pass $((t3 - t2)) s; total $((t3 - t0)) s, status $status" >&2
exit $status
