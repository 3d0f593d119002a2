#!/usr/bin/env bash
# The figures of docs/technique.md, each made by silclip itself:
#   SILCLIP_DATA_DIR=../shared/models scripts/technique-figures.sh [BUILD]
# The closed Stanford bunny, spot with its texture and the built-in knot. Needs a display (run
# under xvfb-run -a otherwise) and ImageMagick (montage and convert) to put the pictures side by side.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
S="$BUILD/bin/silclip"
D="${SILCLIP_DATA_DIR:?set SILCLIP_DATA_DIR to the folder with stanford-bunny.obj and spot/}"
BUNNY="$D/stanford-bunny.obj"
SPOT="$D/spot/spot_triangulated.obj"
SPOT_TEXTURE="$D/spot/spot_texture.png"
F=docs/figures
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
GREY='rgb(112,112,112)'
row() {  # row OUT SIZE IMAGES...: the images side by side on the panels' grey
  local out="$1" size="$2"
  shift 2
  montage "$@" -tile "$#x1" -geometry "$size+4+0" -background "$GREY" "$out"
}
r() { "$S" render "$@" 2>/dev/null >/dev/null; }

# The bunny from the front left, a little above; the close-up of its head and ears.
EYE="--eye 0.11,0.18,0.30 --target -0.017,0.108,0"
HEAD="--eye 0.25,0.20,0.20 --target -0.03,0.13,0 --fov 30"

# 1. The outer progressive hull sequence (paper §3): the original, then 4000, 1000, 300, 100 faces.
r "$BUNNY" --close-holes --mode original $EYE --size 360x360 -o "$T/h0.png"
for n in 4000 1000 300 100; do
  r "$BUNNY" --close-holes --mode coarse --vertex-normals --faces $n $EYE --size 360x360 -o "$T/h$n.png"
done
row "$F/technique_hulls.png" 360x360 "$T/h0.png" "$T/h4000.png" "$T/h1000.png" "$T/h300.png" "$T/h100.png"

# 2. The maps (paper §4): the bunny's 500-face hull shaded by its vertex normals and by the
#    normal map baked from the original; the normal map itself; spot's colour map.
r "$BUNNY" --close-holes --mode coarse --vertex-normals --faces 500 $EYE --size 360x360 -o "$T/m_vn.png"
r "$BUNNY" --close-holes --mode coarse --faces 500 $EYE --size 360x360 -o "$T/m_nm.png"
"$S" bake "$BUNNY" --close-holes --faces 500 -o "$T/bunny_bake" >/dev/null 2>&1
"$S" bake "$SPOT" --texture "$SPOT_TEXTURE" --faces 1000 -o "$T/spot_bake" >/dev/null 2>&1
row "$F/technique_maps.png" 360x360 "$T/m_vn.png" "$T/m_nm.png" "$T/bunny_bake/normal.png" "$T/spot_bake/color.png"

# 3. One node of the anchored-cone forest (paper §5) in the application: its two cones over
#    the viewport, its own edges and its subtree's, and the step-through's read-out.
"$S" view "$BUNNY" --close-holes --panel Forest --set Forest.step=12 --size 1600x1000 --frames 3 \
  --screenshot "$F/technique_forest.png" >/dev/null 2>&1

# 4. The contours and the winding numbers (paper §6): the silhouette's loops in the image
#    plane, then the stencil after every fan.
r "$BUNNY" --close-holes --mode contours --faces 500 $EYE --size 400x400 -o "$T/c.png"
r "$BUNNY" --close-holes --mode stencil --faces 500 $EYE --size 400x400 -o "$T/w.png"
row "$F/technique_contours_winding.png" 400x400 "$T/c.png" "$T/w.png"

# 5. The fans one at a time (paper §6), on the knot: the winding buffer after 8, 24 and 48 of
#    its 67 fans, and after all of them.
KFANS="--eye 0,0.8,3.2 --faces 500 --size 360x360"
for k in 8 24 48; do r builtin:knot --mode stencil --fans $k $KFANS -o "$T/f$k.png"; done
r builtin:knot --mode stencil $KFANS -o "$T/fall.png"
row "$F/technique_fans.png" 360x360 "$T/f8.png" "$T/f24.png" "$T/f48.png" "$T/fall.png"

# 6. The antialiasing (paper §6): the silhouette lines' alpha ramp alone (on white: dark is
#    alpha), then the tip of the ear enlarged five times — the ramp, the clipped hull without it,
#    with it.
r "$BUNNY" --close-holes --mode lines --faces 500 $HEAD --size 360x360 --background white -o "$T/a_lines.png"
r "$BUNNY" --close-holes --mode clipped --faces 500 $HEAD --size 360x360 -o "$T/a_clipped.png"
r "$BUNNY" --close-holes --mode clipped-aa --faces 500 $HEAD --size 360x360 -o "$T/a_aa.png"
for a in lines clipped aa; do
  convert "$T/a_$a.png" -crop 72x72+200+60 +repage -filter point -resize 500% "$T/z_$a.png"
done
row "$F/technique_alpha.png" 360x360 "$T/a_lines.png" "$T/z_lines.png" "$T/z_clipped.png" "$T/z_aa.png"

# 7. What the method cannot do: interior silhouettes come from the coarse hull. The knot where
#    its tube crosses itself: the original, clipped with the 1000-face hull, with the 300-face hull.
KNOT="--eye 0,0.6,3.0 --fov 22"
r builtin:knot --mode original $KNOT --size 400x400 -o "$T/k0.png"
r builtin:knot --mode clipped-aa --faces 1000 $KNOT --size 400x400 -o "$T/k1000.png"
r builtin:knot --mode clipped-aa --faces 300 $KNOT --size 400x400 -o "$T/k300.png"
row "$F/technique_interior.png" 400x400 "$T/k0.png" "$T/k1000.png" "$T/k300.png"
echo "technique-figures: $F/technique_*.png"
