#!/usr/bin/env bash
# Prints the bake table of docs/benchmarks.md: `silclip bake MODEL --faces 500 --texels 512
# --sampler normal|closest --json` for every shared model and built-in.
# Usage: scripts/bake-table.sh BUILD [FACES] [TEXELS]
set -euo pipefail
bin="${1:-build}/bin/silclip"
faces="${2:-500}"
texels="${3:-512}"
data="${SILCLIP_DATA_DIR:-../shared/models}"
models=("$data/stanford-bunny.obj --close-holes" "$data/fandisk.obj" "$data/cow.obj --split-vertices"
        "$data/spot/spot_triangulated.obj --texture $data/spot/spot_texture.png" "builtin:knot" "builtin:holes3")
out=$(mktemp -d)
echo "| model | sampler | atlas | texels | time_s | rays | rays/s | fallback | discontinuities |"
echo "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |"
for spec in "${models[@]}"; do
  for s in normal closest; do
    # shellcheck disable=SC2086
    j=$("$bin" bake $spec --no-cache --faces "$faces" --texels "$texels" --sampler "$s" -o "$out/m" --json 2>/dev/null || true)
    [ -z "$j" ] && { echo "| ${spec%% *} | $s | failed |"; continue; }
    python3 -c "
import json,sys
j=json.loads(sys.argv[1]); name=sys.argv[2].split()[0].split('/')[-1]
print('| %s | %s | %dx%d | %d | %.3f | %d | %.2fM | %.4f | %d |' % (name, j['sampler'], j['width'], j['height'], j['texels'],
  j['time_s'], j['rays'], j['rays_per_s']/1e6, j['fallback_fraction'], j['discontinuities']))" "$j" "$spec"
  done
done
rm -rf "$out"
