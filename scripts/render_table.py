#!/usr/bin/env python3
"""The paper's Table 1 for docs/benchmarks.md: per-frame times of silhouette clipping against
drawing the original, from `silclip render --json --frames K` (medians over the frames), for
a few eyes at 3 bounding radii per model, averaged over the eyes.
Usage: scripts/render_table.py BUILD [SIZE] [FACES]   (SIZE default 1024, FACES default 500)
Run it under a display (xvfb-run -a -s "-screen 0 1600x1000x24" ...)."""
import json
import math
import os
import subprocess
import sys
import tempfile

build = sys.argv[1] if len(sys.argv) > 1 else "build"
size = int(sys.argv[2]) if len(sys.argv) > 2 else 1024
faces = int(sys.argv[3]) if len(sys.argv) > 3 else 500
data = os.environ.get("SILCLIP_DATA_DIR", "../shared/models")
silclip = os.path.join(build, "bin", "silclip")
models = [(os.path.join(data, "stanford-bunny.obj"), ["--close-holes"]), ("builtin:knot", []), ("builtin:holes3", [])]
directions = [(0.3, 0.5, 1.0), (-1.0, 0.2, -0.4), (0.1, -1.0, 0.3)]


def run(args):
    out = subprocess.run([silclip] + args, capture_output=True, text=True, check=True).stdout
    return json.loads(out)


print("| model | original faces | coarse faces | original (GPU) | silhouette extraction (CPU) | stencil setting (CPU + GPU) | coarse rendering (GPU) | total | convex-hull test (CPU) | antialiasing extra | original / total |")
print("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
with tempfile.TemporaryDirectory() as tmp:
    png = os.path.join(tmp, "f.png")
    for path, extra in models:
        info = run(["info", path, "--json"] + extra)
        lo, hi = info["bbox"]["min"], info["bbox"]["max"]
        c = [(a + b) / 2 for a, b in zip(lo, hi)]
        r = 0.5 * math.dist(lo, hi)
        acc = {}
        for d in directions:
            n = math.sqrt(sum(x * x for x in d))
            eye = ",".join("%.9g" % (c[k] + 3 * r * d[k] / n) for k in range(3))
            common = [path, "--eye", eye, "--size", "%dx%d" % (size, size), "--frames", "15", "--faces", str(faces),
                      "-o", png, "--json"] + extra
            o = run(["render", "--mode", "original"] + common)
            cl = run(["render", "--mode", "clipped"] + common)
            aa = run(["render", "--mode", "clipped-aa"] + common)
            vals = {
                "original": o["gpu_ms"]["original"],
                "extract": cl["cpu_ms"]["extract"],
                "stencil": cl["cpu_ms"]["contours"] + cl["cpu_ms"]["fans"] + cl["gpu_ms"]["stencil"],
                "coarse": cl["gpu_ms"]["coarse"],
                "hull": cl["cpu_ms"]["convex_hull_test"],
                "aa": aa["gpu_ms"]["antialias"] + aa["gpu_ms"]["coarse"] - cl["gpu_ms"]["coarse"],
                "coarse_faces": cl["coarse_faces"], "faces": cl["faces"], "renderer": cl["gl_renderer"],
            }
            for k, v in vals.items():
                acc.setdefault(k, []).append(v)
        m = {k: (sum(v) / len(v) if isinstance(v[0], float) else v[0]) for k, v in acc.items()}
        total = m["extract"] + m["stencil"] + m["coarse"]
        name = os.path.basename(path) + (" " + " ".join(extra) if extra else "")
        print("| %s | %d | %d | %.2f ms | %.2f ms | %.2f ms | %.2f ms | %.2f ms | %.2f ms | %.2f ms | %.2f× |" % (
            name, m["faces"], m["coarse_faces"], m["original"], m["extract"], m["stencil"], m["coarse"], total, m["hull"],
            m["aa"], m["original"] / total if total > 0 else 0))
    print("\nGL: %s, %dx%d, %d frames a view (median), %d views a model (mean)." % (m["renderer"], size, size, 15, len(directions)))
