#!/usr/bin/env bash
# `silclip export` measured in a real engine, three.js (r160) in headless Chromium (software
# WebGL, SwiftShader): the closed bunny (500 faces) and spot with its texture (1000 faces),
# exported by BUILD/bin/silclip and drawn by scripts/threejs/measure.html, which says what is
# measured and how. Prints two markdown tables and writes:
#   OUTPREFIX.md            the two tables
#   OUTPREFIX_spot128.png   spot at 128 px, mipmaps and MSAA on: the reference, three.js's frame,
#                           and in red the pixels more than the threshold off (each 2x, unfiltered)
# EXPORT_OPTIONS: more export options for both models (e.g. "--gutter 4").
# Then the Khronos glTF validator's verdict on both files (errors and warnings fail the script).
#   mip/MSAA table  model, size, mipmaps, MSAA, the fraction of the model's pixels off the
#                   2048 px reference by more than 16/255 in some channel, the mean difference
#   tangent table   model, median and 95th percentile angle (degrees) between the normal
#                   three.js shades with and the original's, with TANGENT, without it, flat
# WebGL is SwiftShader through ANGLE (--use-angle=swiftshader; Chromium 156 no longer accepts
# --use-gl=swiftshader). Needs chromium (Debian package; CHROMIUM=PATH for another), npm (three, gltf-validator and
# playwright-core, which drives the browser, are fetched into a temporary folder), node, python3
# and ImageMagick. About 30 s on two cores.
# Usage: SILCLIP_DATA_DIR=../shared/models scripts/export-table.sh BUILD OUTPREFIX
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: scripts/export-table.sh BUILD OUTPREFIX" >&2; exit 2; }
bin="$(cd "$1" 2>/dev/null && pwd)/bin/silclip" && [ -x "$bin" ] ||
  { echo "export-table: no $1/bin/silclip (BUILD is a build folder)" >&2; exit 2; }
mkdir -p "$(dirname "$2")"
prefix="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
data="$(cd "${SILCLIP_DATA_DIR:-../shared/models}" 2>/dev/null && pwd)" ||
  { echo "export-table: no folder ${SILCLIP_DATA_DIR:-../shared/models} (set SILCLIP_DATA_DIR to the models' folder)" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
work="$(mktemp -d)"
server=
trap '[ -n "$server" ] && kill $server 2>/dev/null; rm -rf "$work"' EXIT
cd "$work"
npm install --silent --prefix "$work/npm" three@0.160.0 gltf-validator@2.0.0-dev.3.10 \
  playwright-core@1.49.1 >/dev/null
ln -s "$work/npm/node_modules/three" three
cp "$here/threejs/measure.html" .
bunny="$data/stanford-bunny.obj" spot="$data/spot/spot_triangulated.obj"
for f in "$bunny" "$spot" "$data/spot/spot_texture.png"; do
  [ -f "$f" ] || { echo "export-table: no $f (set SILCLIP_DATA_DIR to the models' folder)" >&2; exit 2; }
done
"$bin" export "$bunny" --close-holes --no-cache --faces 500 ${EXPORT_OPTIONS:-} -o bunny.glb 2>/dev/null
"$bin" export "$spot" --no-cache --texture "$data/spot/spot_texture.png" --faces 1000 ${EXPORT_OPTIONS:-} -o spot.glb 2>/dev/null
# The originals as the export read them (the bunny with its holes closed): every face kept.
faces() { "$bin" info "$@" --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["faces"])'; }
"$bin" hull "$bunny" --close-holes --faces "$(faces "$bunny" --close-holes)" -o bunny_original.obj >/dev/null 2>&1
"$bin" hull "$spot" --faces "$(faces "$spot")" -o spot_original.obj >/dev/null 2>&1
port=$((20000 + $$ % 20000))
python3 -m http.server "$port" --bind 127.0.0.1 >/dev/null 2>&1 &
server=$!
sleep 1
cat > drive.js <<'JS'
// The measure page in headless Chromium through playwright-core: its result once written.
const { chromium } = require(process.argv[2]);
(async () => {
  const browser = await chromium.launch({executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader']});
  const page = await browser.newPage();
  page.on('pageerror', e => console.error('three.js page: ' + e));
  await page.goto(process.argv[3]);
  await page.waitForFunction(() => document.getElementById('result').textContent.length > 0, null, {timeout: 240000});
  const res = await page.evaluate(() => ({result: JSON.parse(document.getElementById('result').textContent),
    figs: ['ref', 'render', 'over'].map(k => document.getElementById('fig-' + k).src)}));
  require('fs').writeFileSync(process.argv[4], JSON.stringify(res));
  await browser.close();
})().catch(e => { console.error(e.message.split('\n')[0]); process.exit(1); });
JS
measure() {  # NAME EYE: the page's result as NAME.json (retried once: a browser that fails to start)
  for _ in 1 2; do
    timeout 300 node drive.js "$work/npm/node_modules/playwright-core" \
      "http://127.0.0.1:$port/measure.html?f=$1.glb&orig=$1_original.obj&eye=$2" "$1.json" && return 0
  done
  echo "export-table: no result from three.js for $1" >&2
  return 1
}
measure bunny 0.6,0.2,2.6
measure spot 1.6,0.5,-2.2
python3 - bunny.json spot.json "$prefix" <<'PY'
import base64, json, sys
*pages, prefix = sys.argv[1:]
mips, tan = [], []
for page in pages:
    got = json.load(open(page))
    r = got['result']
    if 'error' in r: sys.exit(f"export-table: three.js: {r['error']}")
    model = r['file'].replace('.glb', '')
    if r['meshes'] != 1: print(f"export-table: {r['file']} has {r['meshes']} meshes; the first is measured", file=sys.stderr)
    for row in r['mips']:
        mips.append(f"| {model} | {row['size']} | {'on' if row['mips'] else 'off'} | {'on' if row['msaa'] else 'off'} "
                    f"| {row['fraction']:.4f} | {row['mean']:.2f} | {row['pixels']} |")
    n = r['normals']
    tan.append(f"| {model} | {n['tangent']['median']:.2f} | {n['tangent']['p95']:.2f} | {n['derived']['median']:.2f} "
               f"| {n['derived']['p95']:.2f} | {n['flat']['median']:.2f} | {n['flat']['p95']:.2f} | {n['tangent']['pixels']} |")
    if model == 'spot':
        for part, url in zip(('ref', 'render', 'over'), got['figs']):
            open(f'fig-{part}.png', 'wb').write(base64.b64decode(url.split(',', 1)[1]))
    thr = r['threshold']
text = "\n".join([
    f"| model | size px | mipmaps | MSAA | fraction off by > {thr}/255 | mean difference /255 | pixels |",
    "|---|---|---|---|---|---|---|", *mips, "",
    "| model | with TANGENT: median ° | p95 ° | TANGENT deleted: median ° | p95 ° | no normal map: median ° | p95 ° | pixels |",
    "|---|---|---|---|---|---|---|---|", *tan, ""])
open(prefix + '.md', 'w').write(text)
print(text)
PY
# The figure, captioned with OUTPREFIX's name (e.g. before, after): put two side by side with
#   convert A_spot128.png B_spot128.png +append docs/figures/export_mips_spot.png
label() { convert "$1" -filter point -resize 200% -gravity north -background white -splice 0x22 \
  -font DejaVu-Sans -pointsize 14 -annotate +0+3 "$2" "$1"; }
label fig-ref.png "reference: 2048 px, box-filtered"
label fig-render.png "three.js: mipmaps and MSAA"
label fig-over.png "red: off by more than 16/255"
convert fig-ref.png fig-render.png fig-over.png +append -gravity north -background white -splice 0x24 \
  -font DejaVu-Sans-Bold -pointsize 16 -annotate +0+4 "$(basename "$prefix"): spot at 128 px" \
  "$prefix"_spot128.png.tmp.png && mv "$prefix"_spot128.png.tmp.png "$prefix"_spot128.png
echo "wrote $prefix.md and ${prefix}_spot128.png"
node "$here/validate-gltf.js" "$work/npm/node_modules/gltf-validator" bunny.glb spot.glb
