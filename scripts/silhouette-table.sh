#!/usr/bin/env bash
# Prints the paper's Table 2 for docs/benchmarks.md: `silclip silhouette MODEL --views K --json`
# for every shared model and built-in (forest against brute force and flat clusters, with the
# adversarial views checked), then the same run's forests built with the paper's cost ratio
# (--compare-edge-cost 3, timed in the same turns), and the raw JSON lines to $OUT_JSON when set.
# Usage: scripts/silhouette-table.sh BUILD [VIEWS]   (VIEWS default 10000)
set -euo pipefail
bin="${1:-build}/bin/silclip"
views="${2:-10000}"
data="${SILCLIP_DATA_DIR:-../shared/models}"
models=("$data/stanford-bunny.obj --close-holes" "$data/fandisk.obj" "$data/cow.obj --split-vertices"
        "$data/spot/spot_triangulated.obj" "builtin:sphere?level=5" "builtin:knot" "builtin:holes3")
echo "| model | faces | edges | build_s | nodes | memory_mb | silhouette_edges_avg | tested_edges_avg | tested / silhouette | tested_nodes_avg | tree µs | brute µs | speedup | mismatched (random / adversarial) | flat: tested edges | flat: nodes | flat µs | flat speedup |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: | ---: |"
paper_rows=()
for spec in "${models[@]}"; do
  # shellcheck disable=SC2086
  j=$("$bin" silhouette $spec --no-cache --views "$views" --compare-edge-cost 3 --json 2>/dev/null || true)
  [ -z "$j" ] && { echo "| ${spec##*/} | failed |"; continue; }
  [ -n "${OUT_JSON:-}" ] && echo "$j" | python3 -c "import json,sys; print(json.dumps(json.load(sys.stdin)))" >> "$OUT_JSON"
  python3 -c "
import json,sys
j=json.loads(sys.argv[1]); f=j['forest']; fl=j['flat']
print('| %s | %d | %d | %.2f | %d | %.1f | %.0f | %.0f | %.2f | %.0f | %.1f | %.1f | %.2f | %d / %d of %d | %.0f | %d | %.1f | %.2f |' % (
  sys.argv[2], j['faces'], j['edges'], j['build_s'], f['nodes'], f['memory_mb'], j['silhouette_edges_avg'],
  j['tested_edges_avg'], j['tested_per_silhouette_edge'], j['tested_nodes_avg'], j['tree_ns_per_view']/1e3,
  j['brute_ns_per_view']/1e3, j['speedup'], j['mismatched_views'], j['adversarial_mismatched'], j['adversarial_views'],
  fl['tested_edges_avg'], fl['nodes'], fl['ns_per_view']/1e3, fl['speedup']))" "$j" "${spec##*/}"
  paper_rows+=("$(python3 -c "
import json,sys
j=json.loads(sys.argv[1]); c=j['compared']
print('| %s | %.2f | %d | %.1f | %.0f | %.0f | %.2f | %.0f | %.1f | %.1f | %.2f | %d |' % (
  sys.argv[2], c['build_s'], c['nodes'], c['memory_mb'], c['silhouette_edges_avg'], c['tested_edges_avg'],
  c['tested_per_silhouette_edge'], c['tested_nodes_avg'], c['ns_per_view']/1e3, j['tree_ns_per_view']/1e3,
  c['speedup'], c['mismatched_views']))" "$j" "${spec##*/}")")
done
echo
echo "The paper's cost ratio, k_a/k_e = 4/3 (--compare-edge-cost 3), the same run and turns:"
echo
echo "| model | build_s | nodes | memory_mb | silhouette_edges_avg | tested_edges_avg | tested / silhouette | tested_nodes_avg | tree µs | default tree µs | speedup | mismatched |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for row in "${paper_rows[@]}"; do echo "$row"; done
