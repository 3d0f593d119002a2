#!/usr/bin/env bash
# Prints the progressive-hull table of docs/benchmarks.md: every shared model and built-in,
# outer and inner, to 500 and 2,000 faces, with --verify. Usage: scripts/hull-table.sh BUILD
set -euo pipefail
bin="${1:-build}/bin/silclip"
data="${SILCLIP_DATA_DIR:-../shared/models}"
models=("$data/stanford-bunny.obj --close-holes" "$data/fandisk.obj" "$data/cow.obj --split-vertices"
        "$data/spot/spot_triangulated.obj" "builtin:sphere?level=5" "builtin:knot" "builtin:holes3")
out=$(mktemp -d)
echo "| model | direction | faces | time_s | volume / original | collapses | new self-intersections | verified | peak_rss_mb |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | --- | ---: |"
for spec in "${models[@]}"; do
  for dir in outer inner; do
    for n in 500 2000; do
      flag=""; [ "$dir" = inner ] && flag="--inner"
      # shellcheck disable=SC2086
      j=$("$bin" hull $spec --no-cache --faces $n $flag --verify --json -o "$out/h.obj" 2>/dev/null || true)
      [ -z "$j" ] && { echo "| ${spec##*/} | $dir | $n | failed | | | | | |"; continue; }
      python3 -c "
import json,sys
j=json.loads(sys.argv[1]); name=sys.argv[2]
print('| %s | %s | %d | %.2f | %.4f | %d | %d | %s | %.0f |' % (name, j['direction'], j['faces'], j['time_s'],
  j['volume_ratio'], j['collapses'], j['self_intersections'], 'yes' if j.get('verified') else 'no', j['peak_rss_mb']))" "$j" "${spec##*/}"
    done
  done
done
rm -rf "$out"
