"""A silclip window driven like a person would, for the tests that run under Xvfb.

The program is started with `--geometry FILE`; it rewrites FILE (atomically) whenever where its
tabs, drop targets, splitters and items are, or its state, changes. Window reads it and sends
real X events with xdotool (mouse moves in small steps, presses, releases), so the program sees
what it would see from a hand on a mouse.
"""
import atexit
import os
import shutil
import subprocess
import sys
import tempfile
import time

# Every command a mouse test runs beside its windows (silclip silhouette --eye, silclip render)
# reads and writes a preprocessing cache of its own too: nothing of the user's, and no entry an
# older build of the program left there.
os.environ["XDG_CACHE_HOME"] = tempfile.mkdtemp(prefix="silclip-test-commands-cache-")
atexit.register(shutil.rmtree, os.environ["XDG_CACHE_HOME"], True)


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def xdo(*args):
    subprocess.run(["xdotool", *[str(a) for a in args]], check=True)


def center(r):
    return ((r[0] + r[2]) / 2, (r[1] + r[3]) / 2)


def grab(tab):
    """Where a person takes a tab: on its label, left of its close button."""
    return (tab[0] + 6, (tab[1] + tab[3]) / 2)


def parse_geometry(text):
    """The geometry file as dictionaries: tree, leaf, target, splitter, tab, close, float, item,
    state (see ui::DockSpace::describe_geometry and app/workbench.cpp)."""
    g = {"tree": "", "leaf": {}, "target": {}, "splitter": {}, "tab": {}, "close": {}, "float": {}, "item": {},
         "state": {}}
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
        elif f[0] == "item":
            g["item"].setdefault(" ".join(f[5:]), tuple(map(float, f[1:5])))  # the first of a label
        elif f[0] == "state":
            g["state"][f[1]] = " ".join(f[2:])
    return g


class Window:
    def __init__(self, argv, geometry, window_name, cwd=None):
        self.geometry = geometry
        if os.path.exists(geometry):
            os.remove(geometry)
        # A preprocessing cache of its own, empty: nothing of the user's read or written, and no
        # hull level remembered from an earlier run.
        self.cache = tempfile.mkdtemp(prefix="silclip-test-cache-")
        atexit.register(shutil.rmtree, self.cache, True)
        env = dict(os.environ, XDG_CACHE_HOME=self.cache)
        self.proc = subprocess.Popen(argv + ["--geometry", geometry], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, cwd=cwd, env=env)
        self.wait_for(lambda g: g is not None, "the first geometry")
        out = subprocess.run(["xdotool", "search", "--sync", "--onlyvisible", "--name", window_name],
                             capture_output=True, text=True, timeout=20).stdout.split()
        if not out:
            fail("no window named " + window_name)
        self.window = out[0]
        geo = subprocess.run(["xdotool", "getwindowgeometry", self.window], capture_output=True, text=True).stdout
        pos = geo.split("Position:")[1].split()[0]
        self.ox, self.oy = (int(v) for v in pos.split(","))  # Xvfb has no window manager: it stays put

    def read(self):
        try:
            with open(self.geometry) as f:
                return parse_geometry(f.read())
        except FileNotFoundError:
            return None

    def wait_for(self, pred, what, timeout=30.0):
        end = time.time() + timeout
        while time.time() < end:
            if self.proc.poll() is not None:
                fail("the program exited (%s) while waiting for %s: %s" % (self.proc.returncode, what,
                                                                         self.proc.stderr.read()))
            g = self.read()
            if g is not None and pred(g):
                return g
            time.sleep(0.05)
        g = self.read() or {}
        fail("timed out waiting for %s; tree %s, state %s" % (what, g.get("tree"), g.get("state")))

    def move(self, x, y):
        xdo("mousemove", int(self.ox + x), int(self.oy + y))
        time.sleep(0.06)  # a few frames, so the program sees every position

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
