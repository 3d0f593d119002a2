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


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def xdo(*args):
    subprocess.run(["xdotool", *[str(a) for a in args]], check=True)


class Demo:
    def __init__(self, binary, layout, geometry):
        self.geometry = geometry
        if os.path.exists(geometry):
            os.remove(geometry)
        self.proc = subprocess.Popen([binary, "ui-demo", "--size", "1600x1000", "--scale", "1",
                                      "--layout", layout, "--geometry", geometry],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.wait_for(lambda g: g is not None, "the demo's first geometry")
        # The window's top-left on the screen (Xvfb has no window manager: it stays put).
        out = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", "silclip ui-demo"],
                             capture_output=True, text=True, timeout=20).stdout.split()
        if not out:
            fail("no demo window found")
        self.window = out[0]
        geo = subprocess.run(["xdotool", "getwindowgeometry", self.window], capture_output=True, text=True).stdout
        pos = geo.split("Position:")[1].split()[0]
        self.ox, self.oy = (int(v) for v in pos.split(","))

    def read(self):
        try:
            with open(self.geometry) as f:
                text = f.read()
        except FileNotFoundError:
            return None
        g = {"tree": "", "leaf": {}, "target": {}, "splitter": {}, "tab": {}, "close": {}, "float": {}}
        for line in text.splitlines():
            f = line.split(" ")
            if f[0] == "tree":
                g["tree"] = line[5:]
            elif f[0] == "leaf":
                g["leaf"][int(f[1])] = tuple(map(float, f[2:6]))
            elif f[0] == "target":
                g["target"][(int(f[1]), int(f[2]))] = tuple(map(float, f[3:7]))
            elif f[0] == "splitter":
                g["splitter"][int(f[1])] = tuple(map(float, f[2:6]))
            elif f[0] == "tab":
                name = " ".join(f[9:])
                g["tab"][name] = tuple(map(float, f[1:5]))
                g["close"][name] = tuple(map(float, f[5:9]))
            elif f[0] == "float":
                g["float"][" ".join(f[5:])] = tuple(map(float, f[1:5]))
        return g

    def wait_for(self, pred, what, timeout=20.0):
        end = time.time() + timeout
        while time.time() < end:
            if self.proc.poll() is not None:
                fail("the demo exited (%s) while waiting for %s: %s" % (self.proc.returncode, what,
                                                                       self.proc.stderr.read()))
            g = self.read()
            if g is not None and pred(g):
                return g
            time.sleep(0.05)
        fail("timed out waiting for " + what + "; tree is " + str((self.read() or {}).get("tree")))

    def move(self, x, y):
        xdo("mousemove", int(self.ox + x), int(self.oy + y))
        time.sleep(0.06)  # a few frames, so the UI sees every position

    def drag(self, a, b, steps=8):
        self.move(*a)
        xdo("mousedown", 1)
        time.sleep(0.1)
        for i in range(1, steps + 1):
            t = i / steps
            self.move(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
        time.sleep(0.15)
        xdo("mouseup", 1)
        time.sleep(0.15)

    def click(self, p):
        self.move(*p)
        xdo("click", 1)
        time.sleep(0.15)

    def quit(self):
        self.proc.terminate()
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def center(r):
    return ((r[0] + r[2]) / 2, (r[1] + r[3]) / 2)


def grab(tab):  # on the label, left of the close button
    return (tab[0] + 6, (tab[1] + tab[3]) / 2)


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

    def shot(name):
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
