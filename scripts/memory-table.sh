#!/usr/bin/env bash
# Prints the "Memory per stage" table of docs/benchmarks.md: the peak resident memory
# (/usr/bin/time's %M) of each stage's command on one model, and the bytes per face of it.
#   load     silclip info MODEL
#   hull     silclip hull MODEL --faces 500 (outer), and with --inner
#   forest   silclip silhouette MODEL --views 1 (load, forest build, flattened stream, brute force)
#   bake     silclip bake MODEL --faces 500 (default texels)
# Each built, not read back: --no-cache (the preprocessing cache would answer the second run).
# Retained: what the stage keeps afterwards, where a command reports it — the loaded mesh
# (24 bytes a vertex and 12 a face) and the forest's run-time stream (forest.memory_mb).
# Usage: scripts/memory-table.sh BUILD MODEL [LOAD OPTIONS...]
#   scripts/memory-table.sh build ../shared/models/stanford-bunny.obj --close-holes
set -euo pipefail
bin="${1:-build}/bin/silclip"
model="$2"
shift 2
opts=("$@")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # run NAME ARGS...: the command's JSON in $out/NAME.json, its peak KB in $out/NAME.kb
  local name="$1"
  shift
  /usr/bin/time -f "%M %e" -o "$out/$name.time" "$bin" "$@" --json > "$out/$name.json" 2> /dev/null
  cut -d' ' -f1 "$out/$name.time" > "$out/$name.kb"
  cut -d' ' -f2 "$out/$name.time" > "$out/$name.s"
}
run load info "$model" "${opts[@]}"
run outer hull "$model" "${opts[@]}" --no-cache --faces 500 -o "$out/outer.obj"
run inner hull "$model" "${opts[@]}" --no-cache --faces 500 --inner -o "$out/inner.obj"
run forest silhouette "$model" "${opts[@]}" --no-cache --views 1
run bake bake "$model" "${opts[@]}" --no-cache --faces 500 -o "$out/bake"
python3 - "$out" "$model" <<'PY'
import json, os, sys
out, model = sys.argv[1], sys.argv[2]
info = json.load(open(os.path.join(out, 'load.json')))
faces, verts = info['faces'], info['vertices']
def kb(n): return int(open(os.path.join(out, n + '.kb')).read())
def s(n): return float(open(os.path.join(out, n + '.s')).read())
forest = json.load(open(os.path.join(out, 'forest.json')))
stream = forest['forest']['memory_mb'] * 1024 * 1024
mesh = 24 * verts + 12 * faces
rows = [('load (`info`)', 'load', mesh), ('outer hull, 500 faces (`hull --faces 500`)', 'outer', None),
        ('inner hull, 500 faces (`hull --faces 500 --inner`)', 'inner', None),
        ('forest build (`silhouette --views 1`)', 'forest', stream), ('bake, 500 faces (`bake --faces 500`)', 'bake', None)]
print('%s: %s faces, %s vertices' % (os.path.basename(model), format(faces, ','), format(verts, ',')))
print()
print('| stage | peak MB | peak bytes/face | retained MB | retained bytes/face | wall s |')
print('| --- | ---: | ---: | ---: | ---: | ---: |')
for label, n, kept in rows:
    peak = kb(n) * 1024
    k = '—' if kept is None else '%.1f' % (kept / 2**20)
    kf = '—' if kept is None else '%.0f' % (kept / faces)
    print('| %s | %.0f | %.0f | %s | %s | %.1f |' % (label, peak / 2**20, peak / faces, k, kf, s(n)))
PY
