#!/usr/bin/env python3
"""The Viewport panel by mouse and keys, as a person uses a viewer (run under Xvfb by ctest):

  silclip view builtin:sphere?level=4 --faces 500 --geometry FILE, then
  1. a click on the sphere's middle          -> the read-out names a hull face, its nearest
                                                vertex and edge, the distance to the original
                                                and the forest node holding the edge, which is
                                                selected;
  2. a click on the background               -> "nothing here";
  3. a double-click off the middle           -> the orbit pivot (the camera's target) is the
                                                point picked there, on the sphere's surface;
  4. Escape, then F                          -> the pick is cleared and the model framed again:
                                                the target back at the centre;
  5. 1, Ctrl+3, 7                            -> the front, left and top views (the eye on +Z,
                                                -X, +Y of the target);
  6. T, then a drag                          -> free orbit: over the pole, where a turntable
                                                stops;
  7. Copy view                               -> the silclip render command (from the X
                                                clipboard with xclip or xsel when installed,
                                                else from the panel's message);
  8. the view field: a bad string, Enter     -> refused with why; the copied flags, Enter ->
                                                the camera restored.
The read-outs come from --geometry (items "pick: ...", "camera: ...", "view-message: ...").
Exit 0 when every step held, 1 otherwise, 77 (skipped) without xdotool.
"""
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdo_window import Window, center, fail  # noqa: E402


def item_starting(g, prefix):
    for label, rect in g["item"].items():
        if label.startswith(prefix):
            return label, rect
    return None, None


def camera(g):
    """eye, target (tuples), free (bool), node (int) from the "camera: ..." item."""
    label, _ = item_starting(g, "camera: ")
    if label is None:
        return None
    f = label.split()
    out = {}
    for i, t in enumerate(f):
        if t in ("--eye", "--target", "--up"):
            out[t[2:]] = tuple(float(x) for x in f[i + 1].split(","))
        elif t == "free":
            out["free"] = f[i + 1] == "1"
        elif t == "node":
            out["node"] = int(f[i + 1])
    return out


def pick_text(g):
    label, _ = item_starting(g, "pick: ")
    return label or ""


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = os.path.abspath(sys.argv[1])
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="viewer-mouse-"))
    os.makedirs(out, exist_ok=True)

    def shot(name):  # for a person to look at; ImageMagick's import is optional
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out, name)], check=False)

    def key(name):
        # Held for a few frames: a press and release inside one frame would not be seen.
        subprocess.run(["xdotool", "keydown", name], check=True)
        time.sleep(0.15)
        subprocess.run(["xdotool", "keyup", name], check=True)
        time.sleep(0.2)

    w = Window([binary, "view", "builtin:sphere?level=4", "--faces", "500", "--size", "1600x1000", "--scale", "1",
                "--layout", os.path.join(out, "layout.txt"), "--reset-layout"], os.path.join(out, "geometry.txt"),
               "silclip - builtin:sphere", cwd=out)
    try:
        g = w.wait_for(lambda g: g["state"].get("ready") == "1" and "viewport" in g["item"]
                       and camera(g) is not None, "the model ready", 90)
        vp = g["item"]["viewport"]
        c = center(vp)

        # 1. A click on the sphere's middle (retried while the picking index is being built).
        for _ in range(40):
            w.click(c)
            g = w.read()
            if "face" in pick_text(g):
                break
            time.sleep(0.25)
        t = pick_text(g)
        if not t.startswith("pick: hull face"):
            fail("a click on the sphere in clipped-aa mode should pick the hull: " + t)
        for part in ("nearest vertex", "edge", "to the original", "forest node"):
            if part not in t:
                fail("the read-out has no '%s': %s" % (part, t))
        node = int(t.split("forest node ")[1].split()[0])
        g = w.wait_for(lambda g: camera(g)["node"] == node, "the picked edge's node selected")
        shot("1-pick.png")

        # 2. The background: a corner of the picture.
        w.click((vp[0] + 15, vp[3] - 15))
        g = w.wait_for(lambda g: "nothing here" in pick_text(g), "a pick of the background")

        # 3. Double-click a point off the middle: the pivot is there, on the sphere (radius about 1).
        p = (c[0] + 0.12 * (vp[2] - vp[0]), c[1] - 0.08 * (vp[3] - vp[1]))
        w.move(*p)
        subprocess.run(["xdotool", "click", "--repeat", "2", "--delay", "80", "1"], check=True)
        g = w.wait_for(lambda g: "orbit pivot set here" in pick_text(g), "the pivot set by a double-click")
        cam = camera(g)
        r = norm(cam["target"])
        if not 0.95 < r < 1.06:
            fail("the pivot %s is not on the sphere's surface (|p| = %.4f)" % (cam["target"], r))
        shot("2-pivot.png")

        # 4. Escape clears the pick; F then frames the whole model: the target back at the centre.
        w.move(*c)
        key("Escape")
        g = w.wait_for(lambda g: "click the picture" in pick_text(g), "Escape clearing the pick")
        key("f")
        g = w.wait_for(lambda g: norm(camera(g)["target"]) < 1e-6, "F framing the model")

        # 5. The axis views.
        def eye_direction(g):
            cm = camera(g)
            d = sub(cm["eye"], cm["target"])
            n = norm(d)
            return tuple(x / n for x in d)

        for keys, axis, what in ((["1"], (0, 0, 1), "front"), (["ctrl+3"], (-1, 0, 0), "left"),
                                 (["7"], (0, 1, 0), "top")):
            key(keys[0])
            g = w.wait_for(lambda g: sum(a * b for a, b in zip(eye_direction(g), axis)) > 0.999,
                           "the %s view (%s)" % (what, "+".join(keys)))
        shot("3-top.png")

        # 6. T: free orbit, then a vertical drag goes over the pole (a turntable stops at 89 degrees).
        key("1")
        key("t")
        g = w.wait_for(lambda g: camera(g)["free"], "free orbit on")
        # Short drags down, each turning the eye up by well under a right angle, until the
        # picture's up points below the horizon: past the pole.
        over = False
        for _ in range(10):
            w.drag((c[0], c[1] - 50), (c[0], c[1] + 50), steps=6)
            time.sleep(0.2)
            cm = camera(w.read())
            if "up" in cm and cm["up"][1] < 0:
                over = True
                break
        if not over:
            fail("free orbit did not go over the pole: up %s" % (cm.get("up"),))
        shot("4-free.png")

        # 7. Copy view.
        g = w.read()
        button = g["item"].get("Copy view")
        if button is None:
            fail("no Copy view button")
        w.click(center(button))
        g = w.wait_for(lambda g: item_starting(g, "view-message: ")[0] is not None, "the Copy message")
        msg = item_starting(g, "view-message: ")[0]
        copied = None
        for tool in (["xclip", "-selection", "clipboard", "-o"], ["xsel", "--clipboard", "--output"]):
            if shutil.which(tool[0]):
                copied = subprocess.run(tool, capture_output=True, text=True, timeout=10).stdout.strip()
                break
        if copied is None:
            print("note: no xclip or xsel: the clipboard is read from the panel's message")
            copied = msg.split("copied: ", 1)[1] if "copied: " in msg else msg.split(": ", 2)[-1]
        if not copied.startswith("silclip render 'builtin:sphere?level=4' --eye "):
            fail("the copied command is not silclip render of the model: " + copied)
        for flag in ("--eye", "--target", "--fov", "--up", "--size", "--mode clipped-aa", "--faces"):
            if flag not in copied:
                fail("the copied command has no %s: %s" % (flag, copied))
        cam_copied = camera(g)

        # 8. The view field: a string that does not parse is refused with why; the copied flags
        # after a turn restore the camera.
        field = g["item"].get("view")
        if field is None:
            fail("no view field")

        def enter_view(text):
            w.click(center(field))
            time.sleep(0.2)
            subprocess.run(["xdotool", "type", "--delay", "25", "--", text], check=True)
            time.sleep(0.5)
            key("Return")

        enter_view("--eye 1,2 --target 0,0,0")
        g = w.wait_for(lambda g: (item_starting(g, "view-message: ")[0] or "").startswith(
            "view-message: view refused: --eye expects x,y,z"), "the bad view refused")
        key("3")  # turn away, then restore
        g = w.wait_for(lambda g: sum(a * b for a, b in zip(eye_direction(g), (1, 0, 0))) > 0.999, "the right view")
        flags = copied[copied.index("--eye"):copied.index(" -o ")]
        enter_view(flags)
        g = w.wait_for(lambda g: "view restored" in (item_starting(g, "view-message: ")[0] or "") and
                       norm(sub(camera(g)["eye"], cam_copied["eye"])) < 1e-9 and
                       norm(sub(camera(g)["target"], cam_copied["target"])) < 1e-9, "the copied view restored", 60)
        shot("5-restored.png")
        print("PASS")
        return 0
    finally:
        w.quit()


if __name__ == "__main__":
    sys.exit(main())
