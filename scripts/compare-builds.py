#!/usr/bin/env python3
"""Two builds of silclip on the workloads of the library's shared pieces, in alternating runs.

    scripts/compare-builds.py OLD/bin/silclip NEW/bin/silclip [--rounds N] [--models DIR]

Each round runs every workload once with OLD, then once with NEW (then NEW before OLD in the
next round, so neither always runs second); the table gives the median of each over the rounds
and NEW / OLD. The workloads exercise the face hierarchy and the parallel loop (the nesting check
alone is timed in process by bench/bench_shared_pieces.cpp, where two whole commands' difference
would drown in their noise):

- hull: `hull bunny --close-holes --faces 500` (its JSON time_s: the collapses, with the
  hierarchy the new faces are tested against);
- info holes3: `info builtin:holes3`, wall clock (its time_s leaves out the search for all
  self-intersecting pairs, which this row is for);
- bake: `bake bunny --close-holes --faces 500` (its JSON time_s, the hull's time excluded);
- forest build: `silhouette builtin:holes3 --views 64` (its JSON build_s).

Peak resident memory is each command's own peak_rss_mb. Needs SILCLIP_DATA_DIR or --models for
the bunny (the Stanford bunny is not in the repository).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time


def run(binary, args):
    t0 = time.perf_counter()
    p = subprocess.run([binary] + args + ["--json"], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"compare-builds: {binary} {' '.join(args)} failed ({p.returncode}): {p.stderr.strip()}")
    return json.loads(p.stdout), wall


def workloads(bunny, tmp):
    """(name, function of a binary giving (seconds, peak MB)) for each workload."""
    hull = ["hull", bunny, "--close-holes", "--faces", "500", "-o", os.path.join(tmp, "h.obj")]

    def timed(args, key):
        def f(binary):
            j, wall = run(binary, args)
            return (wall if key == "wall" else j[key]), j.get("peak_rss_mb")
        return f

    return [
        ("hull bunny -> 500 faces", timed(hull, "time_s")),
        ("info holes3 (self-intersections)", timed(["info", "builtin:holes3"], "wall")),
        ("bake bunny, 500 faces", timed(["bake", bunny, "--close-holes", "--faces", "500", "-o", os.path.join(tmp, "bake")], "time_s")),
        ("forest build holes3", timed(["silhouette", "builtin:holes3", "--views", "64"], "build_s")),
    ]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--models", default=os.environ.get("SILCLIP_DATA_DIR"))
    a = ap.parse_args()
    if not a.models:
        sys.exit("compare-builds: set SILCLIP_DATA_DIR or --models to the folder with stanford-bunny.obj")
    bunny = os.path.join(a.models, "stanford-bunny.obj")
    with tempfile.TemporaryDirectory() as tmp:
        loads = workloads(bunny, tmp)
        times = {name: {"old": [], "new": []} for name, _ in loads}
        peaks = {name: {"old": [], "new": []} for name, _ in loads}
        for r in range(a.rounds):
            order = [("old", a.old), ("new", a.new)] if r % 2 == 0 else [("new", a.new), ("old", a.old)]
            for name, f in loads:
                for tag, b in order:
                    t, peak = f(b)
                    times[name][tag].append(t)
                    if peak is not None:
                        peaks[name][tag].append(peak)
            print(f"compare-builds: round {r + 1} of {a.rounds} done", file=sys.stderr)
    print("| workload | before, s | after, s | after / before | peak MB before | peak MB after |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, _ in loads:
        o, n = statistics.median(times[name]["old"]), statistics.median(times[name]["new"])
        po = max(peaks[name]["old"]) if peaks[name]["old"] else float("nan")
        pn = max(peaks[name]["new"]) if peaks[name]["new"] else float("nan")
        print(f"| {name} | {o:.3f} | {n:.3f} | {n / o:.2f} | {po:.0f} | {pn:.0f} |")


if __name__ == "__main__":
    main()
