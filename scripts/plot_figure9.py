#!/usr/bin/env python3
"""Table and SVG plot for scripts/figure9.sh: one JSON object per line (silclip silhouette
--json), x = silhouette edges per view, y = µs per view (medians), forest and brute force.
Plain SVG written here: no plotting package is needed to rebuild the figure."""
import json
import os
import sys

rows = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
out = sys.argv[2]
print("| faces | edges | silhouette_edges_avg | tested_edges_avg | tree µs | brute µs | speedup | mismatched |")
print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for r in rows:
    print("| %d | %d | %.0f | %.0f | %.1f | %.1f | %.2f | %d + %d |" % (
        r["faces"], r["edges"], r["silhouette_edges_avg"], r["tested_edges_avg"], r["tree_ns_per_view"] / 1e3,
        r["brute_ns_per_view"] / 1e3, r["speedup"], r["mismatched_views"], r["adversarial_mismatched"]))

W, H, L, B, T, R = 640, 420, 70, 50, 30, 150
xs = [r["silhouette_edges_avg"] for r in rows]
ys = [r["tree_ns_per_view"] / 1e3 for r in rows] + [r["brute_ns_per_view"] / 1e3 for r in rows]
xmax, ymax = max(xs) * 1.1, max(ys) * 1.1


def px(x):
    return L + (W - L - R) * x / xmax


def py(y):
    return H - B - (H - B - T) * y / ymax


svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">' % (W, H),
       '<rect width="100%" height="100%" fill="white"/>',
       '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, H - B, W - R, H - B),
       '<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (L, H - B, L, T)]
for i in range(6):
    x = xmax * i / 5
    y = ymax * i / 5
    svg.append('<text x="%.1f" y="%d" text-anchor="middle">%.0f</text>' % (px(x), H - B + 18, x))
    svg.append('<text x="%d" y="%.1f" text-anchor="end">%.0f</text>' % (L - 6, py(y) + 4, y))
    svg.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (L, py(y), W - R, py(y)))
svg.append('<text x="%d" y="%d" text-anchor="middle">silhouette edges per view (mean)</text>' % ((L + W - R) // 2, H - 12))
svg.append('<text x="18" y="%d" transform="rotate(-90 18 %d)" text-anchor="middle">µs per view (median)</text>' % ((H) // 2, H // 2))
for key, colour, name in (("tree_ns_per_view", "#1f77b4", "forest"), ("brute_ns_per_view", "#d62728", "brute force")):
    pts = [(px(r["silhouette_edges_avg"]), py(r[key] / 1e3)) for r in rows]
    svg.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (colour, " ".join("%.1f,%.1f" % p for p in pts)))
    for (x, y), r in zip(pts, rows):
        svg.append('<circle cx="%.1f" cy="%.1f" r="4" fill="%s"/>' % (x, y, colour))
        if key == "brute_ns_per_view":
            svg.append('<text x="%.1f" y="%.1f" font-size="10">%d faces</text>' % (x + 6, y - 6, r["faces"]))
    ly = H - B - 60 + (0 if key == "tree_ns_per_view" else 20)
    svg.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"/>' % (W - R + 15, ly, W - R + 40, ly, colour))
    svg.append('<text x="%d" y="%d">%s</text>' % (W - R + 45, ly + 4, name))
svg.append('<text x="%d" y="18" text-anchor="middle">Silhouette extraction on bunny approximations (CPU, this machine)</text>' % (W // 2))
svg.append("</svg>")
os.makedirs(os.path.dirname(out), exist_ok=True)
tmp = out + ".tmp"
open(tmp, "w").write("\n".join(svg) + "\n")
os.replace(tmp, out)
