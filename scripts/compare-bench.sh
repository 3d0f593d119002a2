#!/usr/bin/env bash
# The shared pieces' Google Benchmarks of two builds, in alternating processes (docs/benchmarks.md,
# "The shared pieces"):
#   SILCLIP_DATA_DIR=../shared/models scripts/compare-bench.sh OLD/bin/silclip_bench NEW/bin/silclip_bench [ROUNDS]
# Each round runs OLD then NEW: the bunny's nesting check, hull build and bake, then the holes3
# self-intersection search; each process prints the median of 3 (5 for the bake) repetitions as
# CSV rows "build,model,benchmark,iterations,real_time,cpu_time". bench/bench_shared_pieces.cpp
# uses public headers only, so it builds against the older library too (copy it into its bench/).
set -euo pipefail
OLD="$1" NEW="$2" ROUNDS="${3:-3}"
BUNNY="${SILCLIP_DATA_DIR:?set SILCLIP_DATA_DIR to the folder with stanford-bunny.obj}/stanford-bunny.obj"
run() {  # build-name binary model hull-faces filter repetitions
  SILCLIP_BENCH_MODEL="$3" SILCLIP_BENCH_HULL_FACES="$4" "$2" --benchmark_filter="$5" --benchmark_repetitions="$6" \
    --benchmark_report_aggregates_only=true --benchmark_format=csv 2>/dev/null |
    grep median | cut -d, -f1-4 | sed "s|^|$1,$(basename "$3"),|"
}
for ((r = 0; r < ROUNDS; ++r)); do
  for build in old new; do
    bin="$OLD"; [ "$build" = new ] && bin="$NEW"
    run "$build" "$bin" "$BUNNY" 500 'Nesting|HullBuild' 3
    run "$build" "$bin" "$BUNNY" 500 'Bake' 5
    run "$build" "$bin" builtin:holes3 2000 'SelfIntersections' 3
  done
done
