#!/usr/bin/env bash
# docs/figures/export_threejs.png: `silclip export` of the closed bunny (500 faces) and of spot
# with its texture (1000 faces), drawn by three.js in headless Chromium (software WebGL):
# an independent viewer reading the GLB's tangent-space normal map.
# Then the Khronos glTF validator's verdict on both files (errors, warnings), which the docs quote.
# Needs chromium (Debian package), npm (three and gltf-validator are fetched into a temporary
# folder), node and ImageMagick.
# Usage: SILCLIP_DATA_DIR=../shared/models scripts/export-figure.sh BUILD
set -euo pipefail
bin="$(cd "${1:-build}" && pwd)/bin/silclip"
data="$(cd "${SILCLIP_DATA_DIR:-../shared/models}" && pwd)"
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
trap 'kill $server 2>/dev/null || true; rm -rf "$work"' EXIT
cd "$work"
npm install --silent --prefix "$work/npm" three@0.160.0 gltf-validator@2.0.0-dev.3.10 >/dev/null
ln -s "$work/npm/node_modules/three" three
cp "$here/threejs/view.html" .
"$bin" export "$data/stanford-bunny.obj" --close-holes --faces 500 -o bunny.glb 2>/dev/null
"$bin" export "$data/spot/spot_triangulated.obj" --texture "$data/spot/spot_texture.png" --faces 1000 -o spot.glb 2>/dev/null
python3 -m http.server 8765 --bind 127.0.0.1 >/dev/null 2>&1 &
server=$!
sleep 1
shoot() {  # FILE EYE OUT: retried, since a headless screenshot sometimes comes before the first frame
  for _ in 1 2 3 4 5 6; do
    timeout 60 chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
      --window-size=1200,600 --virtual-time-budget=30000 --screenshot="$3" \
      "http://127.0.0.1:8765/view.html?f=$1&eye=$2" >/dev/null 2>&1 || true
    [ "$(stat -c %s "$3" 2>/dev/null || echo 0)" -gt 20000 ] && return 0
  done
  echo "no frame drawn for $1" >&2
  return 1
}
shoot bunny.glb 0.6,0.2,2.6 bunny.png
shoot spot.glb 1.6,0.5,-2.2 spot.png
out="$here/../docs/figures/export_threejs.png"
convert bunny.png spot.png -append -resize 900x "$out.tmp.png" && mv "$out.tmp.png" "$out"
echo "wrote $out"
node "$here/validate-gltf.js" "$work/npm/node_modules/gltf-validator" bunny.glb spot.glb
