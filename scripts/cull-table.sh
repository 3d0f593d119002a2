#!/bin/bash
# Close-ups of the closed bunny drawn whole and with render --cull (frustum culling, the
# contours closed off screen): the silhouette edges and the CPU per stage, median of 31 frames.
# Usage: scripts/cull-table.sh [BUILD_DIR]   (SILCLIP_DATA_DIR must hold stanford-bunny.obj;
# needs a display: run under xvfb-run -a). The pictures are the same (gltest_culled_frame).
set -euo pipefail
B=${1:-build}/bin/silclip
M=${SILCLIP_DATA_DIR:?set SILCLIP_DATA_DIR}/stanford-bunny.obj
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
views=("0.05,0.12,0.12 -0.03,0.15,0" "-0.1,0.1,0.15 -0.06,0.12,0.02" "0.15,0.05,0.1 0.02,0.08,0.01" "0.0,0.2,0.1 -0.02,0.16,-0.01" "-0.12,0.02,-0.1 -0.04,0.06,-0.02")
for v in "${views[@]}"; do set -- $v
for c in "" --cull; do
$B render $M --close-holes --mode clipped --faces 500 --eye $1 --target $2 --fov 20 --size 1280x800 --frames 31 -o "$out/cb.png" --json $c 2>/dev/null | python3 -c "
import json,sys; j=json.load(sys.stdin); c=j['cpu_ms']
print('%-6s edges %5d  extract %.3f contours %.3f fans %.3f total %.3f open %s k %s' % ('${c:-whole}', j['silhouette_edges'], c['extract'], c['contours'], c['fans'], c['extract']+c['contours']+c['fans'], j.get('open_ends'), j.get('winding_offset')))"
done; done
