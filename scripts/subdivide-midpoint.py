#!/usr/bin/env python3
"""Midpoint subdivision of a triangle OBJ: every face split into four through its edges' midpoints,
N times (4^N times the faces, the surface unchanged). Makes the large scans the benchmarks measure
from a closed model, e.g. the closed bunny twice: 69,674 -> 1,114,784 faces.

    scripts/subdivide-midpoint.py IN.obj OUT.obj [N]

Reads `v` and `f` lines only (polygons are fanned; `v/t/n` corners keep their vertex index)."""
import os
import sys


def read_obj(path):
    vs, fs = [], []
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                vs.append((float(p[1]), float(p[2]), float(p[3])))
            elif p[0] == "f":
                idx = [int(c.split("/")[0]) for c in p[1:]]
                idx = [i - 1 if i > 0 else len(vs) + i for i in idx]
                for k in range(1, len(idx) - 1):
                    fs.append((idx[0], idx[k], idx[k + 1]))
    return vs, fs


def subdivide(vs, fs):
    mid = {}

    def m(a, b):
        key = (a, b) if a < b else (b, a)
        i = mid.get(key)
        if i is None:
            pa, pb = vs[a], vs[b]
            i = len(vs)
            vs.append(((pa[0] + pb[0]) * 0.5, (pa[1] + pb[1]) * 0.5, (pa[2] + pb[2]) * 0.5))
            mid[key] = i
        return i

    out = []
    for a, b, c in fs:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return vs, out


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit("usage: subdivide-midpoint.py IN.obj OUT.obj [N]")
    n = int(sys.argv[3]) if len(sys.argv) == 4 else 1
    vs, fs = read_obj(sys.argv[1])
    for _ in range(n):
        vs, fs = subdivide(vs, fs)
    tmp = sys.argv[2] + ".tmp"
    with open(tmp, "w") as f:
        f.write("# %d vertices, %d faces\n" % (len(vs), len(fs)))
        f.writelines("v %.17g %.17g %.17g\n" % v for v in vs)
        f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in fs)
    os.replace(tmp, sys.argv[2])
    print("%s: %d vertices, %d faces" % (sys.argv[2], len(vs), len(fs)), file=sys.stderr)


if __name__ == "__main__":
    main()
