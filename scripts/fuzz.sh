#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang (-fsanitize=fuzzer,address,undefined) in their
# own build folder and runs each for N seconds from the seed corpus in tests/fuzz_corpus/.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      (default 60 s; all eight targets)
#
# Environment: FUZZ_SEED and FUZZ_RUNS (set both for a reproducible pass: libFuzzer's seed and
# the number of inputs per target, SECONDS_PER_TARGET then only a cap; the same commit, seed and
# count explore the same inputs on any machine; unset: a fresh random seed, the time decides),
# FUZZ_BUILD (default build-fuzz), FUZZ_JOBS (build jobs, default 2), FUZZ_PREBUILT
# (set: FUZZ_BUILD already holds the targets, built by the caller, e.g. scripts/ci-hostile.sh),
# CLANGXX / CLANG (default /usr/bin/clang++, /usr/bin/clang). Needs Debian's libclang-rt-14-dev
# (libFuzzer's runtime). Each run starts from a copy of the seed corpus in
# FUZZ_BUILD/corpus/TARGET, which keeps what it finds between runs; a crash leaves its input in
# FUZZ_BUILD/findings/TARGET and the script exits 1 after running every target.
set -euo pipefail

SECONDS_PER_TARGET="${1:-60}"
shift || true
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="${FUZZ_BUILD:-$ROOT/build-fuzz}"
JOBS="${FUZZ_JOBS:-2}"
CXX_BIN="${CLANGXX:-/usr/bin/clang++}"
CC_BIN="${CLANG:-/usr/bin/clang}"
ALL_TARGETS=(obj ply off stl gltf glb load_mesh cache_entry)
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=("${ALL_TARGETS[@]}")

if ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1; then
  echo "fuzz.sh: libFuzzer's runtime is missing: apt-get install libclang-rt-14-dev" >&2
  exit 2
fi

t0=$(date +%s)
mkdir -p "$BUILD"
if [ -z "${FUZZ_PREBUILT:-}" ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER="$CXX_BIN" -DCMAKE_C_COMPILER="$CC_BIN" "${launcher[@]}" \
    -DSILCLIP_FUZZ=ON -DSILCLIP_TESTS=OFF -DSILCLIP_BENCHMARKS=OFF >"$BUILD/configure.log" 2>&1 ||
    { cat "$BUILD/configure.log" >&2; exit 1; }
  build_targets=()
  for t in "${TARGETS[@]}"; do build_targets+=("fuzz_$t"); done
  cmake --build "$BUILD" -j"$JOBS" --target "${build_targets[@]}"
  echo "fuzz.sh: built ${#build_targets[@]} targets in $(( $(date +%s) - t0 )) s" >&2
fi

status=0
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
for t in "${TARGETS[@]}"; do
  corpus="$BUILD/corpus/$t"
  findings="$BUILD/findings/$t"
  mkdir -p "$corpus" "$findings"
  cp -n "$ROOT/tests/fuzz_corpus/$t/"* "$corpus/" 2>/dev/null || true
  ts=$(date +%s)
  # -rss_limit_mb / -malloc_limit_mb: the readers' caps keep every allocation far below these;
  # -timeout: one input taking 10 s is a hang. The work folder of the inputs is private.
  mkdir -p "$BUILD/tmp"
  repeat=()
  [ -n "${FUZZ_SEED:-}" ] && repeat+=(-seed="$FUZZ_SEED")
  [ -n "${FUZZ_RUNS:-}" ] && repeat+=(-runs="$FUZZ_RUNS")
  if ! (cd "$findings" && TMPDIR="$BUILD/tmp" "$BUILD/bin/fuzz_$t" "$corpus" "${repeat[@]}" \
          -max_total_time="$SECONDS_PER_TARGET" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
          -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$findings/" \
          >"$BUILD/fuzz_$t.log" 2>&1); then
    status=1
    echo "fuzz.sh: fuzz_$t FOUND A PROBLEM: see $BUILD/fuzz_$t.log and $findings/" >&2
    grep -m3 -E "ERROR|runtime error|SUMMARY" "$BUILD/fuzz_$t.log" >&2 || true
  fi
  runs=$(grep -m1 -oE "stat::number_of_executed_units: *[0-9]+" "$BUILD/fuzz_$t.log" | grep -oE "[0-9]+$" || echo "?")
  echo "fuzz.sh: fuzz_$t: $runs inputs in $(( $(date +%s) - ts )) s, corpus $(ls "$corpus" | wc -l) files" >&2
done
echo "fuzz.sh: total $(( $(date +%s) - t0 )) s" >&2
exit $status
