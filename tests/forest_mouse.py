#!/usr/bin/env python3
"""The Forest panel's step-through by mouse and keys: X events from xdotool, under Xvfb.

    xvfb-run -a -s "-screen 0 1600x1000x24" tests/forest_mouse.py build/bin/silclip [OUT_DIR]

Starts `silclip view builtin:sphere?level=4 --panel Forest --set Forest.step=5 --geometry G` and:
  1. waits for the forest: the step-through stands at node 5, as --set asked; every item of the
     panel (the "what is this" text, the buttons, the speed, the counter, the colour legend) lies
     inside the panel;
  2. clicks ">|"                         -> node K of K, where K, the edges tested and found equal
                                            what `silclip silhouette --eye` (the library's
                                            extraction) reports for the same eye;
     clicks ">" at the end               -> still K (stepping past the end stops there);
  3. clicks "|<", then "<"               -> node 0, and still 0 (past the start);
     clicks ">" three times, "<" once    -> node 2;
  4. PageDown twice, PageUp once         -> node 3;
  5. Space                               -> it plays (the counter climbs) and stops by itself at K;
  6. drags across the viewport           -> the eye moved: the trace restarts at node 0 and says so,
                                            its K again the library's for the new eye;
  7. the "nodes" view: clicks the first root -> it is selected; "show", "clear" and the legend lie
                                            inside the panel; "clear" clears it;
  8. again at 1280x800: every item inside the panel in both views.
Screenshots of each step go to OUT_DIR. Exit 0 when every step held, 1 otherwise, 77 (skipped)
without xdotool.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdo_window import Window, center, fail, xdo  # noqa: E402

MODEL = "builtin:sphere?level=4"
BUTTONS = ["forest start", "forest back", "forest on", "forest end", "forest speed"]


def trace(g):
    """The step-through's read-out: step, K, tested, found, playing, restarted, eye."""
    for label in g["item"]:
        if label.startswith("forest trace "):
            f = label.split(" ")
            return {"step": int(f[3]), "of": int(f[5]), "tested": int(f[7]), "found": int(f[9]),
                    "playing": f[11] == "1", "restarted": f[13] == "1", "eye": f[15]}
    return None


def forest_leaf(g):
    tab = g["tab"].get("Forest")
    if tab is None:
        fail("no Forest tab")
    for leaf in g["leaf"].values():
        if leaf[0] <= tab[0] and tab[2] <= leaf[2] and leaf[1] <= tab[1] and tab[3] <= leaf[3]:
            return leaf
    fail("no leaf holds the Forest tab")


def expect_inside(g, labels, where):
    leaf = forest_leaf(g)
    for label in labels:
        r = g["item"].get(label)
        if r is None:
            fail("%s: no item %r" % (where, label))
        if r[0] < leaf[0] or r[2] > leaf[2] or r[1] < leaf[1] or r[3] > leaf[3]:
            fail("%s: %r at %s lies outside the Forest panel %s" % (where, label, r, leaf))


def step_items(g):
    legend = [k for k in g["item"] if k.startswith("legend ")]
    if len(legend) < 5:
        fail("the step-through's legend has %d entries" % len(legend))
    return ["forest what", "forest stats", "forest counter", "forest play"] + BUTTONS + legend


def library(binary, out, eye):
    """What the library's extraction reports for this eye (silclip silhouette --eye)."""
    r = subprocess.run([binary, "silhouette", MODEL, "--eye", eye, "-o", os.path.join(out, "edges.obj"), "--json"],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = os.path.abspath(sys.argv[1])
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="forest-mouse-"))
    os.makedirs(out, exist_ok=True)

    def shot(name):  # for a person to look at; ImageMagick's import is optional
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out, name)], check=False)

    def start(size, extra):
        return Window([binary, "view", MODEL, "--size", size, "--scale", "1", "--layout", os.path.join(out, "layout.txt"),
                       "--reset-layout", "--panel", "Forest"] + extra, os.path.join(out, "geometry.txt"),
                      "silclip - builtin:sphere", cwd=out)

    # 1. Ready, at the step --set asked for.
    w = start("1600x1000", ["--set", "Forest.step=5", "--set", "Forest.speed=40"])
    g = w.wait_for(lambda g: g["state"].get("ready") == "1" and trace(g) is not None, "the step-through", 90)
    t = trace(g)
    if t["step"] != 5:
        fail("--set Forest.step=5 shows node %d" % t["step"])
    expect_inside(g, step_items(g), "1600x1000, step through")
    shot("1-step5.png")

    def click(label):
        r = w.read()["item"].get(label)
        if r is None:
            fail("no button " + label)
        w.click(center(r))

    def at(step, what):
        return trace(w.wait_for(lambda g: trace(g) is not None and trace(g)["step"] == step, what))

    # 2. To the end: the library's totals for this eye.
    click("forest end")
    t = at(trace(w.read())["of"], "the end")
    lib = library(binary, out, t["eye"])
    if (t["of"], t["tested"], t["found"]) != (lib["tested_nodes"], lib["tested_edges"], lib["silhouette_edges"]):
        fail("at the end: %d nodes, %d edges tested, %d found; the extraction: %d, %d, %d" %
             (t["of"], t["tested"], t["found"], lib["tested_nodes"], lib["tested_edges"], lib["silhouette_edges"]))
    K = t["of"]
    shot("2-end.png")
    click("forest on")
    time.sleep(0.3)
    if trace(w.read())["step"] != K:
        fail("past the end: node %d of %d" % (trace(w.read())["step"], K))

    # 3. The start, past it, and single steps.
    click("forest start")
    at(0, "the start")
    click("forest back")
    time.sleep(0.3)
    if trace(w.read())["step"] != 0:
        fail("past the start: node %d" % trace(w.read())["step"])
    for _ in range(3):
        click("forest on")
    click("forest back")
    at(2, "node 2 after three on and one back")

    # 4. The keys, with the mouse over the panel (Xvfb has no window manager: focus follows it).
    w.move(*center(w.read()["item"]["forest counter"]))
    for key in ["Next", "Next", "Prior"]:
        xdo("key", key)
        time.sleep(0.15)
    at(3, "node 3 after PageDown, PageDown, PageUp")

    # 5. Space plays; it stops by itself at the end.
    xdo("key", "space")
    w.wait_for(lambda g: trace(g)["playing"] and trace(g)["step"] > 3, "playing")
    g = w.wait_for(lambda g: not trace(g)["playing"], "playing stopped", 30)
    if trace(g)["step"] != K:
        fail("playing stopped at node %d of %d" % (trace(g)["step"], K))
    shot("3-played.png")

    # 6. The eye moves: the trace restarts, for the new eye.
    vp = center(w.read()["item"]["viewport"])
    w.drag((vp[0] - 60, vp[1]), (vp[0] + 60, vp[1] + 30))
    g = w.wait_for(lambda g: trace(g)["restarted"] and trace(g)["eye"] != t["eye"], "the trace restarted")
    t2 = trace(g)
    if t2["step"] != 0:
        fail("a restarted trace stands at node %d" % t2["step"])
    lib = library(binary, out, t2["eye"])
    if t2["of"] != lib["tested_nodes"]:
        fail("the new eye's walk has %d nodes, the extraction %d" % (t2["of"], lib["tested_nodes"]))
    shot("4-restarted.png")

    # 7. The nodes view: select the first root, then clear.
    click("nodes")
    g = w.wait_for(lambda g: any(k.startswith("node 0:") for k in g["item"]), "the node list")
    w.click(center(g["item"][next(k for k in g["item"] if k.startswith("node 0:"))]))
    g = w.wait_for(lambda g: "clear" in g["item"], "node 0 selected")
    expect_inside(g, ["forest what", "forest stats", "forest selected", "show", "clear", "legend own", "legend below",
                      "legend front", "legend back"], "1600x1000, nodes")
    shot("5-selected.png")
    click("clear")
    w.wait_for(lambda g: "clear" not in g["item"], "the selection cleared")
    w.quit()

    # 8. The smaller window: every item inside, in both views.
    w = start("1280x800", ["--set", "Forest.step=7", "--node", "0"])
    g = w.wait_for(lambda g: g["state"].get("ready") == "1" and trace(g) is not None, "the step-through", 90)
    expect_inside(g, step_items(g), "1280x800, step through")
    shot("6-small-step.png")
    click("nodes")
    g = w.wait_for(lambda g: "clear" in g["item"], "the nodes view")
    expect_inside(g, ["forest what", "forest stats", "forest selected", "show", "clear", "legend own", "legend below",
                      "legend front", "legend back"], "1280x800, nodes")
    shot("7-small-nodes.png")
    w.quit()
    print("forest_mouse: every step held")
    return 0


if __name__ == "__main__":
    sys.exit(main())
