#!/usr/bin/env bash
# The view-adaptive silhouette clipping figures and tables (docs/benchmarks.md, "A scene:
# view-adaptive levels" and "Speed against error of the adaptive levels"; docs/technique.md,
# "Adapting to the view"), all from `silclip bench --scene` on the closed Stanford bunny:
#   - the 64-bunny dolly for tau = 0.25, 0.5, 1, 2, 4 px: frame and extraction time against the
#     coverage error, as a markdown table and docs/figures/scene_speed_error.png;
#   - the lone bunny at 1/8 of the window's height on an orbit, for the same tau;
#   - docs/figures/scene_levels.png: the dolly's middle frame at tau = 0.5 px, every instance
#     labelled with its silhouette and hull levels' faces.
# Needs a display (run under xvfb-run -a), ImageMagick's convert and SILCLIP_DATA_DIR (default
# ../shared/models). GPU times are whatever GL the display gives (software GL under Xvfb).
# Usage: scripts/scene-figures.sh BUILD [FRAMES] [RUNS]   (FRAMES: frames per path, default 24;
# RUNS: a folder that keeps every run's JSON and the figure's label list, default a temporary one)
set -euo pipefail
bin="${1:-build}/bin/silclip"
frames="${2:-24}"
data="${SILCLIP_DATA_DIR:-../shared/models}"
here="$(cd "$(dirname "$0")" && pwd)"
figures="$here/../docs/figures"
bunny="$data/stanford-bunny.obj"
[ -f "$bunny" ] || { echo "scene-figures.sh: $bunny not found (set SILCLIP_DATA_DIR)" >&2; exit 2; }
command -v convert >/dev/null || { echo "scene-figures.sh: ImageMagick's convert is needed" >&2; exit 2; }
if [ -n "${3:-}" ]; then
  tmp="$3"
  mkdir -p "$tmp"
else
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
fi

for tau in 0.25 0.5 1 2 4; do
  extra=()
  [ "$tau" = 0.5 ] && extra=(--figure "$tmp/levels.png")
  echo "scene-figures.sh: 64 bunnies, dolly, tau $tau px..." >&2
  "$bin" bench --scene "$bunny" --close-holes --tau "$tau" --path-frames "$frames" --json "${extra[@]}" \
    > "$tmp/scene_$tau.json"
  echo "scene-figures.sh: one bunny at 1/8 of the height, orbit, tau $tau px..." >&2
  "$bin" bench --scene "$bunny" --close-holes --tau "$tau" --instances 1 --height-fraction 0.125 --path orbit \
    --path-frames "$frames" --size 1024x1024 --json > "$tmp/single_$tau.json"
done

python3 "$here/plot_scene.py" "$tmp" "$tmp/speed_error.svg"
convert -density 96 "$tmp/speed_error.svg" "$figures/scene_speed_error.png"

# The levels figure: each instance's label at its projected centre (silhouette faces / hull
# faces), nearest last so that its label is on top, and a caption.
args=()
while read -r x y sl hl sf hf; do
  [ "${x:0:1}" = "#" ] && continue
  px=$(printf '%.0f' "$x"); py=$(printf '%.0f' "$y")
  args+=(-annotate "+$((px > 22 ? px - 22 : 0))+$py" "$sf/$hf")
done < "$tmp/levels.labels.txt"
convert "$tmp/levels.png" -font DejaVu-Sans -pointsize 10 -fill '#102040' -undercolor '#ffffffc0' "${args[@]}" \
  -gravity north -pointsize 13 -undercolor none -fill black \
  -annotate +0+8 "64 bunnies (69,674 faces) at tau = 0.5 px: each labelled silhouette faces / hull faces" \
  "$figures/scene_levels.png"
echo "scene-figures.sh: wrote $figures/scene_speed_error.png and $figures/scene_levels.png" >&2
