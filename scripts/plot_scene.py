#!/usr/bin/env python3
"""Tables and SVG plot for scripts/scene-figures.sh: DIR holds scene_TAU.json (the 64-instance
dolly) and single_TAU.json (one instance at 1/8 of the window's height, orbit), each the JSON
object of `silclip bench --scene --json`. Prints two markdown tables (speed against error per
tau) and writes the SVG: time relative to full resolution and coverage error, against tau.
Plain SVG written here: no plotting package is needed to rebuild the figure."""
import glob
import json
import math
import os
import sys

folder, out = sys.argv[1], sys.argv[2]


def load(prefix):
    runs = []
    for path in glob.glob(os.path.join(folder, prefix + "_*.json")):
        with open(path) as f:
            runs.append(json.load(f))
    return sorted(runs, key=lambda r: r["tau_px"])


def mean_faces(run):
    """Mean silhouette faces per instance and frame (the ladder level's faces)."""
    faces = [l["faces"] for l in run["ladder"]["levels"]]
    used = [faces[k] for fr in run["per_frame"] for k in fr["silhouette_levels"]]
    return sum(used) / max(1, len(used))


def table(title, runs):
    print("%s\n" % title)
    print("| τ px | silhouette faces (mean) | edges extracted per frame (adaptive / full) | extraction µs per frame "
          "(adaptive / full) | extraction time ratio | frame ms, median (adaptive / full) | coverage error max | "
          "max, outlines < %d px | mean |" % runs[0]["short_outline_px"])
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for r in runs:
        n = r["frames"]
        ea = sum(f["extracted_edges"]["adaptive"] for f in r["per_frame"]) / n
        ef = sum(f["extracted_edges"]["full"] for f in r["per_frame"]) / n
        print("| %g | %.0f | %.0f / %.0f | %.0f / %.0f | %.3f | %.1f / %.1f | %.3f | %.3f | %.3f |" % (
            r["tau_px"], mean_faces(r), ea, ef, r["extraction_us_per_frame"]["adaptive"],
            r["extraction_us_per_frame"]["full"], r["extraction_time_ratio"], r["frame_ms_median"]["adaptive"],
            r["frame_ms_median"]["full"], r["max_coverage_error"], r["max_coverage_error_short_outlines"],
            r["mean_coverage_error"]))
    print()


scene, single = load("scene"), load("single")
if scene:
    r = scene[0]
    table("%d instances of %s, %s path of %d frames, %dx%d (%s)" % (
        r["instances"], os.path.basename(r["model"]), r["path"], r["frames"], r["width"], r["height"],
        r["gl_renderer"]), scene)
if single:
    r = single[0]
    table("One instance at %g of the window's height, %s path of %d frames, %dx%d" % (
        r["height_fraction"], r["path"], r["frames"], r["width"], r["height"]), single)

# Two panels against tau (log2 axis): time relative to full resolution, and coverage error.
W, H, PW, L, B, T, GAP = 980, 440, 380, 64, 60, 40, 110
taus = sorted({r["tau_px"] for r in scene + single})
lo, hi = math.log2(min(taus)), math.log2(max(taus))


def px(panel, tau):
    x0 = L + panel * (PW + GAP)
    return x0 + PW * (math.log2(tau) - lo) / max(1e-9, hi - lo)


def py(v, vmax):
    return H - B - (H - B - T) * v / vmax


svg = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="DejaVu Sans" font-size="12">' % (W, H),
       '<rect width="100%" height="100%" fill="white"/>']
series = [
    (0, "extraction_time_ratio", "scene: extraction time", "#1f77b4", scene, ""),
    (0, "frame_ratio", "scene: frame time", "#1f77b4", scene, "6,4"),
    (0, "extraction_time_ratio", "1/8 height: extraction time", "#d62728", single, ""),
    (0, "frame_ratio", "1/8 height: frame time", "#d62728", single, "6,4"),
    (1, "max_coverage_error", "scene: max", "#1f77b4", scene, ""),
    (1, "mean_coverage_error", "scene: mean", "#1f77b4", scene, "6,4"),
    (1, "max_coverage_error", "1/8 height: max", "#d62728", single, ""),
    (1, "mean_coverage_error", "1/8 height: mean", "#d62728", single, "6,4"),
]


def value(r, key):
    if key == "frame_ratio":
        f = r["frame_ms_median"]
        return f["adaptive"] / f["full"] if f["full"] > 0 else 0
    return r[key]


def nice_step(v):
    """A round tick step near v / 5 (1, 2 or 5 times a power of ten)."""
    e = 10 ** math.floor(math.log10(v / 5))
    return next(m * e for m in (1, 2, 5, 10) if m * e >= v / 5)


vmax = []
for top in (max([1.0] + [value(r, k) for p, k, _, _, runs, _ in series if p == 0 for r in runs]),
            max([max(taus)] + [value(r, k) for p, k, _, _, runs, _ in series if p == 1 for r in runs])):
    step = nice_step(top)
    vmax.append(step * math.ceil(top / step + 1e-9))
titles = ["time relative to full-resolution clipping", "coverage error against full resolution (px per outline px)"]
for panel in (0, 1):
    x0 = L + panel * (PW + GAP)
    svg.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (x0, H - B, x0 + PW, H - B))
    svg.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="black"/>' % (x0, H - B, x0, T))
    svg.append('<text x="%d" y="%d" text-anchor="middle" font-size="13">%s</text>' % (x0 + PW // 2, T - 14, titles[panel]))
    for tau in taus:
        svg.append('<text x="%.1f" y="%d" text-anchor="middle">%g</text>' % (px(panel, tau), H - B + 18, tau))
    svg.append('<text x="%d" y="%d" text-anchor="middle">τ (px), the bound on the projected deviation</text>' % (
        x0 + PW // 2, H - B + 40))
    step = nice_step(vmax[panel])
    for i in range(int(round(vmax[panel] / step)) + 1):
        v = step * i
        svg.append('<text x="%d" y="%.1f" text-anchor="end">%g</text>' % (x0 - 6, py(v, vmax[panel]) + 4, round(v, 6)))
        svg.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (x0, py(v, vmax[panel]), x0 + PW,
                                                                                 py(v, vmax[panel])))
# The bound itself in the error panel: the outline moves by at most τ.
pts = [(px(1, t), py(t, vmax[1])) for t in taus]
svg.append('<polyline fill="none" stroke="#888" stroke-width="1.5" stroke-dasharray="2,3" points="%s"/>' % " ".join(
    "%.1f,%.1f" % p for p in pts))
svg.append('<text x="%.1f" y="%.1f" fill="#666" font-size="11">τ</text>' % (pts[-1][0] + 4, pts[-1][1] + 4))
legend_y = [T + 8, T + 8]
for panel, key, name, colour, runs, dash in series:
    if not runs:
        continue
    pts = [(px(panel, r["tau_px"]), py(value(r, key), vmax[panel])) for r in runs]
    svg.append('<polyline fill="none" stroke="%s" stroke-width="2" stroke-dasharray="%s" points="%s"/>' % (
        colour, dash or "none", " ".join("%.1f,%.1f" % p for p in pts)))
    for x, y in pts:
        svg.append('<circle cx="%.1f" cy="%.1f" r="3.5" fill="%s"/>' % (x, y, colour))
    lx = L + panel * (PW + GAP) + 12
    svg.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2" stroke-dasharray="%s"/>' % (
        lx, legend_y[panel], lx + 24, legend_y[panel], colour, dash or "none"))
    svg.append('<text x="%d" y="%d" font-size="11">%s</text>' % (lx + 30, legend_y[panel] + 4, name))
    legend_y[panel] += 16
svg.append('</svg>')
with open(out, "w") as f:
    f.write("\n".join(svg) + "\n")
