#!/usr/bin/env python3
"""Docking by mouse in the real demo window: X events from xdotool, under Xvfb.

    xvfb-run -a -s "-screen 0 1600x1000x24" tests/ui_demo_mouse.py build/bin/silclip [OUT_DIR]

Starts `silclip ui-demo --layout L --geometry G`, reads where the tabs, drop targets and
splitters are from G (rewritten by the demo whenever they change), and like a person:
  1. drags the Tree tab onto the Plots panel's right drop target    -> Plots' leaf splits
  2. drags the Table tab out into the Image panel, off the targets  -> Table floats
  3. drags the floating Table by its title onto Values' centre      -> a tab beside Values
  4. drags the first splitter 80 px right                           -> the left column widens
  5. clicks the x on the Help tab                                   -> Help closes
then quits and starts the demo again on the same layout file: the tree must come back as it
was left. Each step is checked on the tree the demo reports and on the saved file; screenshots
of the screen after each step go to OUT_DIR (default: a temporary folder) for a person to look
at. Exit status 0 when every step held, 1 otherwise (77 when xdotool is missing: skipped).
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdo_window import Window, center, fail, grab  # noqa: E402


def Demo(binary, layout, geometry):
    return Window([binary, "ui-demo", "--size", "1600x1000", "--scale", "1", "--layout", layout], geometry,
                  "silclip ui-demo")


def leaf_of(g, panel):
    """The leaf whose rectangle holds the panel's tab."""
    tab = g["tab"][panel]
    for i, r in g["leaf"].items():
        if r[0] <= tab[0] < r[2] and r[1] <= tab[1] < r[3]:
            return i
    fail("no leaf holds the tab of " + panel)


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = sys.argv[1]
    out_dir = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="ui-demo-mouse-")
    os.makedirs(out_dir, exist_ok=True)
    layout = os.path.join(out_dir, "layout.txt")
    geometry = os.path.join(out_dir, "geometry.txt")
    if os.path.exists(layout):
        os.remove(layout)

    def shot(name):  # for a person to look at; ImageMagick's import is optional
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out_dir, name)], check=False)

    d = Demo(binary, layout, geometry)
    g = d.read()
    if g["tree"] != "X0.26(Y0.64([Basics*]|[Tree*])|X0.67(Y0.50([Plots*]|X0.50([Image*]|[Table*]))|Y0.64([Values*]|[Help,Stats*])))":
        fail("unexpected default tree " + g["tree"])
    shot("0-default.png")
    if os.path.exists(layout):
        fail("the default layout was written before any change")

    # 1. Tree onto Plots' right target: Plots' leaf splits into [Plots | Tree].
    plots = leaf_of(g, "Plots")
    d.drag(grab(g["tab"]["Tree"]), center(g["target"][(plots, 2)]))
    g = d.wait_for(lambda g: "[Plots*]|[Tree*]" in g["tree"], "Tree docked right of Plots")
    shot("1-docked-right.png")

    # 2. Table dragged out, released inside the Image panel away from its targets: it floats.
    img = g["leaf"][leaf_of(g, "Image")]
    d.drag(grab(g["tab"]["Table"]), (img[0] + 60, img[1] + 50))
    g = d.wait_for(lambda g: "Table" in g["float"] and "Table" not in g["tree"], "Table floating")
    shot("2-floating.png")

    # 3. The floating Table by its title onto Values' centre: a second tab there.
    title = g["float"]["Table"]
    values = leaf_of(g, "Values")
    d.drag((title[0] + 30, (title[1] + title[3]) / 2), center(g["target"][(values, 0)]))
    g = d.wait_for(lambda g: "[Values,Table*]" in g["tree"], "Table docked as a tab beside Values")
    shot("3-tabbed.png")

    # 4. The root splitter 80 px to the right.
    before = g["leaf"][leaf_of(g, "Basics")][2] - g["leaf"][leaf_of(g, "Basics")][0]
    s = g["splitter"][0]
    d.drag(center(s), (center(s)[0] + 80, center(s)[1]))
    g = d.wait_for(lambda g: abs((g["leaf"][leaf_of(g, "Basics")][2] - g["leaf"][leaf_of(g, "Basics")][0])
                                 - (before + 80)) <= 2, "the left column 80 px wider")
    shot("4-resized.png")

    # 5. The x on the Help tab closes it.
    d.click(center(g["close"]["Help"]))
    g = d.wait_for(lambda g: "Help" not in g["tree"], "Help closed")
    shot("5-closed.png")
    final_tree = g["tree"]

    time.sleep(0.3)
    d.quit()
    if not os.path.exists(layout):
        fail("the layout was not saved")
    with open(layout) as f:
        saved = f.read()
    if "panel\t0\t" not in saved:
        fail("the saved layout does not record Help as closed")

    # Restart on the same file: the same tree.
    d = Demo(binary, layout, geometry)
    g = d.read()
    shot("6-restored.png")
    d.quit()
    if g["tree"] != final_tree:
        fail("restored tree %s differs from %s" % (g["tree"], final_tree))
    print("ok: docked, floated, re-docked, resized, closed and restored: " + final_tree)
    print("screenshots in " + out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
