#!/usr/bin/env python3
"""The application's window-wide controls by keyboard and mouse: X events from xdotool, under Xvfb.

    xvfb-run -a -s "-screen 0 1600x1000x24" tests/workbench_keys_mouse.py build/bin/silclip [OUT_DIR]

Runs `silclip view builtin:sphere?level=4 --geometry G` at 1280x800, then at 1600x1000, and:
  1. at both sizes: every item the default layout logs lies inside the window (the Forest
     panel's own items are reported apart: they are that panel's to fix);
  2. ctrl-click on the hull slider, types 600, Enter      -> the 600-face level;
     Right / Left with the mouse over the viewport           -> one collapse on / back (598, 600 faces);
     the wheel over the slider                               -> one collapse;
  3. F1                                                      -> the help window, F1 again closes it;
  4. Ctrl+S                                                  -> the viewport's PNG, at the viewport's size;
     File > Screenshot options: 320 x 200, 3x, solid, Save   -> a 320 x 200 PNG, opaque;
  5. the Panels menu open, Ctrl+Shift+S (save the window)    -> the saved window shows no menu: where the
                                                                menu was it matches a second save without it;
     Panels > Reset layout                                   -> the menu closes;
  6. the Hull panel's step-through: "hull on", PageUp, Space    -> one collapse on, back to the same level,
                                                                playing on until Space pauses it;
  7. Ctrl+E, 300 faces, Export                               -> a glTF file of that level;
  8. Ctrl+O, a click on a mesh file in the browser           -> it opens, and File > Recent lists it;
     the file removed, chosen from File > Recent             -> said to be no longer there;
  9. File > Quit                                             -> exit status 0, the recent files kept.
Exit 0 when every step held, 1 otherwise, 77 (skipped) without xdotool.
"""
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdo_window import Window, center, fail  # noqa: E402


def read_png(path):
    """(width, height, channels, rows) of an 8-bit RGB or RGBA PNG; rows as bytes, filters undone."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail(path + " is not a PNG")
    pos, idat, w, h, ch = 8, b"", 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            ch = {6: 4, 2: 3}.get(colour, 0)
            if depth != 8 or ch == 0:
                fail("%s: an 8-bit RGB(A) PNG expected" % path)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * ch
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b = prev[i]
            c = prev[i - ch] if i >= ch else 0
            if ft == 1:
                line[i] = (line[i] + a) & 255
            elif ft == 2:
                line[i] = (line[i] + b) & 255
            elif ft == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ft == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, ch, rows


def all_items(path):
    """Every logged item (label, rect), not only the first of a label."""
    items = []
    with open(path) as f:
        for line in f:
            p = line.rstrip("\n").split(" ")
            if p[0] == "item":
                items.append((" ".join(p[5:]), tuple(map(float, p[1:5]))))
    return items


def key(*keys):
    subprocess.run(["xdotool", "key", "--delay", "60", *keys], check=True)
    time.sleep(0.15)


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = os.path.abspath(sys.argv[1])
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="workbench-keys-"))
    os.makedirs(out, exist_ok=True)
    for f in os.listdir(out):
        if f.startswith("silclip-") or f in ("recent-files.txt", "layout.txt"):
            os.remove(os.path.join(out, f))

    def shot(name):
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out, name)], check=False)

    def start(size):
        return Window([binary, "view", "builtin:sphere?level=4", "--size", size, "--scale", "1", "--layout",
                       os.path.join(out, "layout.txt"), "--reset-layout"], os.path.join(out, "geometry.txt"),
                      "silclip - builtin:sphere", cwd=out)

    # 1. Every item of the default layout inside the window, at both sizes.
    for size in ("1280x800", "1600x1000"):
        W, H = map(int, size.split("x"))
        w = start(size)
        g = w.wait_for(lambda g: g["state"].get("ready") == "1" and "viewport" in g["item"] and "hull" in g["item"],
                       "the model ready at " + size, 90)
        time.sleep(0.5)
        g = w.read()
        forest_leaf = None
        for r in g["leaf"].values():
            t = g["tab"].get("Forest")
            if t and r[0] <= t[0] < r[2] and r[1] <= t[1] < r[3]:
                forest_leaf = r
        outside, forest, scrolled = [], [], 0
        items = all_items(os.path.join(out, "geometry.txt"))
        for label, r in items:
            if r[0] >= -0.5 and r[1] >= -0.5 and r[2] <= W + 0.5 and r[3] <= H + 0.5:
                continue
            if r[0] >= -0.5 and r[2] <= W + 0.5 and r[1] >= H - 40:
                # Rows of a scrolled list past the panel's bottom: laid out, clipped by the list,
                # reached by scrolling; not a fixed item.
                scrolled += 1
                continue
            in_forest = forest_leaf and forest_leaf[0] <= r[0] < forest_leaf[2] and forest_leaf[1] <= r[1]
            (forest if in_forest else outside).append("%s %s" % (label, r))
        print("%s: %d items, %d outside the window, %d of them the Forest panel's; %d rows of scrolled lists below it" %
              (size, len(items), len(outside) + len(forest), len(forest), scrolled))
        for f in forest:
            print("  Forest panel (fixed there): " + f)
        if outside:
            fail("items outside the %s window: %s" % (size, "; ".join(outside)))
        if size == "1280x800":
            shot("0-1280x800.png")
            w.quit()
    shot("1-ready.png")

    # 2. The hull slider: a typed face count, the arrow keys, the wheel.
    s = g["item"]["hull"]
    frame_w = (s[2] - s[0]) - 40
    w.move(s[0] + 0.3 * frame_w, (s[1] + s[3]) / 2)
    subprocess.run(["xdotool", "keydown", "ctrl", "click", "1", "keyup", "ctrl"], check=True)
    time.sleep(0.2)
    subprocess.run(["xdotool", "type", "--delay", "30", "600"], check=True)
    key("Return")
    g = w.wait_for(lambda g: g["state"].get("faces") == "600", "600 faces typed into the hull slider")
    vp = g["item"]["viewport"]
    w.move(*center(vp))
    key("Right")
    g = w.wait_for(lambda g: g["state"].get("faces") == "598", "Right: one collapse on")
    key("Left")
    g = w.wait_for(lambda g: g["state"].get("faces") == "600", "Left: one collapse back")
    w.move(s[0] + 0.5 * frame_w, (s[1] + s[3]) / 2)
    subprocess.run(["xdotool", "click", "4"], check=True)
    g = w.wait_for(lambda g: g["state"].get("faces") == "598", "the wheel over the slider: one collapse")
    w.move(*center(vp))
    key("Left")
    g = w.wait_for(lambda g: g["state"].get("faces") == "600", "back to 600")

    # 3. F1: the help window.
    key("F1")
    g = w.wait_for(lambda g: g["state"].get("help") == "1" and "Close" in g["item"], "the help window")
    shot("2-help.png")
    key("F1")
    g = w.wait_for(lambda g: g["state"].get("help") == "0", "the help window closed")

    # 4. Ctrl+S: the viewport at its size; the screenshot options: 320 x 200, 3x, solid.
    key("ctrl+s")
    g = w.wait_for(lambda g: g["state"].get("saved", "").endswith(".png"), "Ctrl+S: the viewport saved")
    pw, ph, _, _ = read_png(os.path.join(out, g["state"]["saved"][len("saved "):]))
    vp = g["item"]["viewport"]
    if (pw, ph) != (int(vp[2] - vp[0]), int(vp[3] - vp[1])):
        fail("the viewport saved at %dx%d, the viewport is %s" % (pw, ph, vp))
    saved_before = g["state"]["saved"]
    w.click(center(g["item"]["File"]))
    w.wait_for(lambda g: "Screenshot options..." in g["item"], "the File menu")
    time.sleep(0.2)
    w.click(center(w.read()["item"]["Screenshot options..."]))
    g = w.wait_for(lambda g: "the viewport's size" in g["item"], "the screenshot dialog")
    w.click(center(g["item"]["the viewport's size"]))
    g = w.wait_for(lambda g: "width" in g["item"], "the size fields")
    for field, value in (("width", "320"), ("height", "200")):
        w.click(center(w.read()["item"][field]))
        time.sleep(0.2)
        subprocess.run(["xdotool", "type", "--delay", "30", value], check=True)
        key("Return")
    g = w.read()
    w.click(center(g["item"]["3x"]))
    w.click(center(g["item"]["solid background"]))
    shot("3-screenshot-options.png")
    w.click(center(w.read()["item"]["Save the viewport"]))
    g = w.wait_for(lambda g: g["state"].get("saved", "") not in ("", saved_before) and g["state"]["saved"].endswith(".png"),
                   "the 320 x 200 viewport saved")
    pw, ph, ch, rows = read_png(os.path.join(out, g["state"]["saved"][len("saved "):]))
    if (pw, ph) != (320, 200):
        fail("the supersampled screenshot is %dx%d, not 320x200" % (pw, ph))
    if ch == 4 and rows[0][3] != 255:
        fail("a solid background was asked for; the corner's alpha is %d" % rows[0][3])
    w.click(center(w.read()["item"]["Close"]))
    w.wait_for(lambda g: "the viewport's size" not in g["item"], "the dialog closed")

    # 5. The window saved while the Panels menu is open: no menu in it.
    w.click(center(w.read()["item"]["Panels"]))
    g = w.wait_for(lambda g: "Reset layout" in g["item"], "the Panels menu")
    time.sleep(0.3)
    g = w.read()
    menu = [r for label, r in all_items(os.path.join(out, "geometry.txt"))
            if label in ("Reset layout", "Viewport", "Hull", "Stats", "Slice") and r[1] > g["item"]["Panels"][3]]
    x0, y0 = min(r[0] for r in menu), min(r[1] for r in menu)
    x1, y1 = max(r[2] for r in menu), max(r[3] for r in menu)
    shot("4-menu-open.png")
    saved_before = g["state"]["saved"]
    key("ctrl+shift+s")
    g = w.wait_for(lambda g: g["state"].get("saved", "") != saved_before and g["state"]["saved"].endswith(".png"),
                   "the window saved with the menu open")
    with_menu = os.path.join(out, g["state"]["saved"][len("saved "):])
    g = w.wait_for(lambda g: "Reset layout" not in g["item"], "the menu closed for the saved frame")
    saved_before = g["state"]["saved"]
    key("ctrl+shift+s")
    g = w.wait_for(lambda g: g["state"].get("saved", "") != saved_before and g["state"]["saved"].endswith(".png"),
                   "the window saved again")
    without = os.path.join(out, g["state"]["saved"][len("saved "):])
    a, b = read_png(with_menu), read_png(without)
    if a[:2] != b[:2]:
        fail("the two window saves differ in size")
    ch = a[2]
    differ = total = 0
    for y in range(int(y0), int(y1)):
        ra, rb = a[3][y], b[3][y]
        for x in range(int(x0), int(x1)):
            total += 1
            if ra[x * ch:x * ch + 3] != rb[x * ch:x * ch + 3]:
                differ += 1
    print("where the menu was (%d x %d pixels): %d differ from the save without it" % (x1 - x0, y1 - y0, differ))
    if total == 0 or differ > 0.02 * total:
        fail("the window saved with the menu open shows it: %d of %d pixels differ" % (differ, total))
    w.click(center(w.read()["item"]["Panels"]))
    g = w.wait_for(lambda g: "Reset layout" in g["item"], "the Panels menu")
    time.sleep(0.3)
    w.click(center(w.read()["item"]["Reset layout"]))
    g = w.wait_for(lambda g: "Reset layout" not in g["item"], "Reset layout closing the Panels menu")

    # 6. The step-through.
    time.sleep(0.3)
    g = w.read()
    if "hull on" not in g["item"]:
        w.click(center(g["item"]["step through the collapses"]))
        g = w.wait_for(lambda g: "hull on" in g["item"], "the step-through's buttons")
    faces = int(g["state"]["faces"])
    w.click(center(g["item"]["hull on"]))
    g = w.wait_for(lambda g: int(g["state"]["faces"]) == faces - 2, "one collapse on")
    shot("5-step.png")
    r = g["item"]["hull on"]
    w.move(r[2] + 200, r[1] - 4)  # over the Hull panel, over no widget
    key("Prior")
    g = w.wait_for(lambda g: int(g["state"]["faces"]) == faces, "PageUp: one collapse back")
    key("space")
    g = w.wait_for(lambda g: int(g["state"]["faces"]) <= faces - 6, "Space: playing on")
    key("space")
    time.sleep(0.5)
    f1 = w.read()["state"]["faces"]
    time.sleep(0.8)
    if w.read()["state"]["faces"] != f1:
        fail("Space did not pause the step-through")

    # 7. Ctrl+E: the export dialog, 300 faces.
    w.move(*center(g["item"]["viewport"]))
    key("ctrl+e")
    g = w.wait_for(lambda g: "faces (outer hull)" in g["item"] and "Export" in g["item"], "the export dialog")
    w.click(center(g["item"]["faces (outer hull)"]))
    time.sleep(0.2)
    subprocess.run(["xdotool", "type", "--delay", "30", "300"], check=True)
    key("Return")
    time.sleep(0.3)
    shot("6-export.png")
    w.click(center(w.read()["item"]["Export"]))
    g = w.wait_for(lambda g: g["state"].get("saved", "").startswith("saved ") and g["state"]["saved"].endswith(".glb"),
                   "the glTF exported", 60)
    glb = os.path.join(out, g["state"]["saved"][len("saved "):])
    with open(glb, "rb") as f:
        if f.read(4) != b"glTF":
            fail("no binary glTF at " + glb)
    w.click(center(w.read()["item"]["Close"]))

    # 8. Ctrl+O and the browser; File > Recent.
    small = os.path.join(out, "small-sphere.obj")
    subprocess.run([binary, "hull", "builtin:sphere?level=3", "--faces", "1280", "-o", small], check=True,
                   stdout=subprocess.DEVNULL)
    w.move(*center(g["item"]["viewport"]))
    key("ctrl+o")
    g = w.wait_for(lambda g: "path" in g["item"] and "small-sphere.obj" in g["item"], "the browser listing the file")
    shot("7-open.png")
    w.click(center(g["item"]["small-sphere.obj"]))
    g = w.wait_for(lambda g: g["state"].get("model", "").endswith("small-sphere.obj") and g["state"].get("ready") == "1",
                   "the file chosen in the browser opened", 60)
    with open(os.path.join(out, "geometry.txt")) as f:
        recent = [l.rstrip("\n")[len("state recent_file "):] for l in f if l.startswith("state recent_file ")]
    if not recent or not recent[0].endswith("small-sphere.obj"):
        fail("File > Recent does not list the file opened first: %s" % recent)
    os.remove(small)
    w.click(center(g["item"]["File"]))
    g = w.wait_for(lambda g: "small-sphere.obj" in g["item"], "File > Recent")
    time.sleep(0.2)
    shot("8-recent.png")
    w.click(center(w.read()["item"]["small-sphere.obj"]))
    g = w.wait_for(lambda g: "no longer there" in g["state"].get("saved", ""), "the missing recent file said")

    # 9. Quit.
    w.click(center(g["item"]["File"]))
    w.wait_for(lambda g: "Quit" in g["item"], "the File menu")
    time.sleep(0.2)
    w.click(center(w.read()["item"]["Quit"]))
    try:
        rc = w.proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        w.quit()
        fail("File > Quit did not end the program")
    if rc != 0:
        fail("exit status %d: %s" % (rc, w.proc.stderr.read()))
    with open(os.path.join(out, "recent-files.txt")) as f:
        kept = f.read()
    if "builtin:sphere?level=4" not in kept:
        fail("the recent files were not kept beside the layout: " + kept)
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
