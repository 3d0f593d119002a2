#!/usr/bin/env bash
# The paper's Figure 9: extraction time against silhouette size for bunny approximations (the
# outer progressive hull at 500, 4,000, 20,000 and 50,000 faces, and the closed original),
# forest and brute force. Prints the table and writes docs/figures/figure9.svg.
# Usage: scripts/figure9.sh BUILD [VIEWS]   (VIEWS default 2000)
set -euo pipefail
bin="${1:-build}/bin/silclip"
views="${2:-2000}"
data="${SILCLIP_DATA_DIR:-../shared/models}"
here="$(cd "$(dirname "$0")" && pwd)"
tmp=$(mktemp)
for n in 500 4000 20000 50000 69674; do
  "$bin" silhouette "$data/stanford-bunny.obj" --close-holes --no-cache --faces "$n" --views "$views" --adversarial 200 --json \
    2>/dev/null | python3 -c "import json,sys; print(json.dumps(json.load(sys.stdin)))" >> "$tmp"
done
python3 "$here/plot_figure9.py" "$tmp" "$here/../docs/figures/figure9.svg"
rm -f "$tmp"
