#!/usr/bin/env bash
# The nesting inspector's figures in docs/nesting_inspector.md, on the closed Stanford bunny:
#   SILCLIP_DATA_DIR=../shared/models scripts/inspector-figures.sh [BUILD]
# A bad hull to inspect: the bunny's 500-face outer hull shrunk by 2 % about the centroid of its
# vertices, so the original pokes out of it. Needs a display (run under xvfb-run -a otherwise).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
S="$BUILD/bin/silclip"
M="${SILCLIP_DATA_DIR:?set SILCLIP_DATA_DIR to the folder with stanford-bunny.obj}/stanford-bunny.obj"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
"$S" hull "$M" --close-holes --faces 500 -o "$T/bunny500.obj" >/dev/null
python3 - "$T/bunny500.obj" "$T/bunny500_shrunk.obj" <<'PY'
import sys
lines = open(sys.argv[1]).read().splitlines()
vs = [list(map(float, l.split()[1:4])) for l in lines if l.startswith("v ")]
c = [sum(v[k] for v in vs) / len(vs) for k in range(3)]
with open(sys.argv[2], "w") as out:
    for l in lines:
        if l.startswith("v "):
            v = list(map(float, l.split()[1:4]))
            l = "v " + " ".join(repr(c[k] + 0.98 * (v[k] - c[k])) for k in range(3))
        out.write(l + "\n")
PY
shot() { "$S" view "$M" --close-holes "$@" --size 1600x1000 --frames 3; }
shot --hull "$T/bunny500_shrunk.obj" --panel Nesting --set Nesting.view=1 --screenshot docs/figures/inspector_xray.png
shot --panel Nesting --set Nesting.view=2 --screenshot docs/figures/inspector_gap_map.png
shot --hull "$T/bunny500_shrunk.obj" --panel Slice --set Slice.axis=1 --set Slice.at=300 --set Slice.zoom=250 \
  --screenshot docs/figures/inspector_slice.png
shot --faces 300 --panel Nesting --set Nesting.collapse=1 --screenshot docs/figures/inspector_collapse.png
