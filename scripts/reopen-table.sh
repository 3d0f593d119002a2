#!/usr/bin/env bash
# Prints the "Opening a model: cold and cached" table of docs/benchmarks.md: for each model, the
# application opened twice with a fresh preprocessing cache (XDG_CACHE_HOME pointed at an empty
# folder), `silclip view MODEL --screenshot OUT.png` under xvfb-run — cold (everything built, then
# stored), then warm (everything read back) — and the time to the first clipped frame the
# application prints on stdout ("view: first clipped frame after T s, N faces (load ...; outer
# hulls ...); cache: ..."), with the
# whole run's wall time and peak memory.
# Usage: scripts/reopen-table.sh BUILD 'MODEL [FLAGS]' ...
#   e.g. scripts/reopen-table.sh build "$SILCLIP_DATA_DIR/stanford-bunny.obj --close-holes" bunny_sub2.obj
# Default models: the shared closed bunny and builtin:knot. REOPEN_CACHE=DIR: that folder as
# XDG_CACHE_HOME instead of a fresh one, kept afterwards (its "cold" row is then cold only when
# DIR starts empty; a second run times the cached open again without rebuilding).
#
set -euo pipefail
bin="$(cd "${1:-build}" && pwd)/bin/silclip"
shift || true
data="${SILCLIP_DATA_DIR:-../shared/models}"
models=("$@")
[ ${#models[@]} -eq 0 ] && models=("$data/stanford-bunny.obj --close-holes" "builtin:knot")
export LIBGL_ALWAYS_SOFTWARE="${LIBGL_ALWAYS_SOFTWARE:-1}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| model | faces | open | first clipped frame (s) | whole run (s) | peak memory (MB) | where the time went |"
echo "| --- | ---: | --- | ---: | ---: | ---: | --- |"
for spec in "${models[@]}"; do
  export XDG_CACHE_HOME="${REOPEN_CACHE:-$work/cache-$RANDOM$RANDOM}"  # a fresh, empty cache for each model
  mkdir -p "$XDG_CACHE_HOME"
  for run in cold warm; do
    # shellcheck disable=SC2086
    if ! /usr/bin/time -f "time %e s %M KB" -o "$work/time" \
         xvfb-run -a -s "-screen 0 1600x1000x24" "$bin" view $spec \
         --screenshot "$work/shot.png" --size 1200x800 >"$work/out" 2>"$work/err"; then
      echo "| ${spec%% *} | | $run | failed: $(tail -n 1 "$work/err") | | | |"
      continue
    fi
    python3 - "$spec" "$run" "$work/out" "$work/time" <<'EOF'
import re, sys
spec, run, out, tm = sys.argv[1:5]
text = open(out).read()
m = re.search(r"first clipped frame after ([0-9.]+) s, ([0-9,]+) faces \((.*)\); cache: (.*)", text)
t = re.search(r"time ([0-9.]+) s ([0-9]+) KB", open(tm).read())
name = spec.split()[0].split("/")[-1]
print("| %s | %s | %s | %s | %s | %.0f | %s |" % (
    name, m.group(2) if m else "", run, m.group(1) if m else "none", t.group(1) if t else "",
    int(t.group(2)) / 1024 if t else 0, m.group(3) + "; " + m.group(4) if m else text.strip().splitlines()[-1:]))
EOF
  done
done
