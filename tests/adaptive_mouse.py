#!/usr/bin/env python3
"""The Viewport's view-adaptive silhouette levels by mouse (run under Xvfb by ctest):

  silclip view builtin:sphere?level=4 --faces 200 --set Viewport.tau=2 --geometry FILE, then
  1. the model ready, adaptive off           -> "levels: built when adaptive is turned on"
                                                beside the checkbox (nothing is built for a
                                                model never viewed adaptively); no adaptive
                                                line over the picture; the slider shows the
                                                --set value (tau 2 px);
  2. a click on "adaptive"                   -> the levels are built in the background
                                                ("levels: N, 5,120 to ... faces"), then the line
                                                over the picture says which silhouette level
                                                and which hull this frame uses and the
                                                projected error;
  3. the tau slider dragged to its left end  -> tau 0.1 px in the line, a level no coarser;
  4. the wheel dollies out, notch by notch   -> the silhouette level grows coarser (never finer
                                                on the way out) and its error stays within tau;
  5. the wheel dollies back in to the model  -> the line says the eye is near the model: the
                                                original's silhouette;
  6. File > Quit                             -> the layout file holds adaptive 1 and tau 0.1.
The line comes from --geometry (items "adaptive: ...", "adaptive-levels: ...").
Exit 0 when every step held, 1 otherwise, 77 (skipped) without xdotool.
"""
import os
import re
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


def line(g):
    return item_starting(g, "adaptive: ")[0] or ""


def level_of(text):
    """(level, error px) from the adaptive line, level 0 for the original, None otherwise."""
    m = re.search(r"silhouette from level (\d+) of \d+ \(([0-9,]+) faces\), error ([0-9.e+-]+) px", text)
    if m:
        return int(m.group(1)), float(m.group(3))
    if "silhouette from the original" in text:
        return 0, 0.0
    return None


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = os.path.abspath(sys.argv[1])
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="adaptive-mouse-"))
    os.makedirs(out, exist_ok=True)

    def shot(name):  # for a person to look at; ImageMagick's import is optional
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out, name)], check=False)

    layout = os.path.join(out, "layout.txt")
    w = Window([binary, "view", "builtin:sphere?level=4", "--faces", "200", "--size", "1600x1000", "--scale", "1",
                "--layout", layout, "--reset-layout", "--set", "Viewport.tau=2"], os.path.join(out, "geometry.txt"),
               "silclip - builtin:sphere", cwd=out)
    try:
        # 1. The model ready, adaptive off: no levels built.
        g = w.wait_for(lambda g: g["state"].get("ready") == "1" and
                       (item_starting(g, "adaptive-levels: ")[0] or "").startswith(
                           "adaptive-levels: levels: built when adaptive is turned on"),
                       "the model ready, its levels not built", 90)
        if line(g):
            fail("an adaptive line while adaptive is off: " + line(g))
        box = g["item"].get("adaptive")
        slider = item_starting(g, "tau")[1]
        if box is None or slider is None:
            fail("no adaptive checkbox or tau slider among the items")
        vp = g["item"]["viewport"]

        # 2. Adaptive on: the levels built, then the line over the picture, at the --set tau.
        w.click(center(box))
        g = w.wait_for(lambda g: re.match(r"adaptive-levels: levels: \d+, 5,120 to",
                                          item_starting(g, "adaptive-levels: ")[0] or ""),
                       "the silhouette levels built", 90)
        said = item_starting(g, "adaptive-levels: ")[0]
        n = int(re.match(r"adaptive-levels: levels: (\d+)", said).group(1))
        if n < 3:
            fail("the sphere's ladder should have several levels: " + said)
        g = w.wait_for(lambda g: line(g).startswith("adaptive: adaptive, tau 2 px: "), "the adaptive line", 20)
        w.move(*center(vp))  # a frame drawn with the mouse over the picture
        g = w.wait_for(lambda g: level_of(line(g)) is not None, "a level in the line", 20)
        if "hull: the level shown (200 faces)" not in line(g):
            fail("the line does not name the hull drawn: " + line(g))
        start_level = level_of(line(g))[0]
        shot("1-adaptive-on.png")

        # 3. The slider to its left end: tau 0.1 px.
        w.drag((slider[0] + 0.6 * (slider[2] - slider[0]), (slider[1] + slider[3]) / 2),
               (slider[0] - 40, (slider[1] + slider[3]) / 2))
        w.move(*center(vp))
        g = w.wait_for(lambda g: line(g).startswith("adaptive: adaptive, tau 0.1 px: ") and level_of(line(g)) is not None,
                       "tau 0.1 px in the line", 20)
        level, _ = level_of(line(g))
        if level > start_level:
            fail("a smaller tau gave a coarser level: %d after %d (%s)" % (level, start_level, line(g)))

        # 4. Dolly out notch by notch (the wheel down over the picture): the level never goes finer.
        seen = [level]
        for notch in range(36):
            w.move(*center(vp))
            subprocess.run(["xdotool", "click", "5"], check=True)
            time.sleep(0.12)
            g = w.read()
            lv = level_of(line(g))
            if lv is None:
                continue
            if lv[1] > 0.1 + 1e-9:
                fail("the projected error %.3g px exceeds tau: %s" % (lv[1], line(g)))
            if lv[0] < seen[-1]:
                fail("the level went finer while dollying out: %s after %s" % (lv[0], seen))
            seen.append(lv[0])
        time.sleep(0.3)
        g = w.read()
        far = level_of(line(g))
        if far is None or far[0] <= level:
            fail("dollying out did not coarsen the silhouette level: %s (levels seen %s)" % (line(g), seen))
        shot("2-far.png")

        # 5. Back in to the model (the zoom stops at a hundredth of its radius from the centre).
        for notch in range(80):
            w.move(*center(vp))
            subprocess.run(["xdotool", "click", "4"], check=True)
            time.sleep(0.05)
        g = w.wait_for(lambda g: "near the model" in line(g), "the eye near the model said", 20)
        shot("3-near.png")

        # 6. File > Quit: the options are saved with the layout.
        w.click(center(g["item"]["File"]))
        g = w.wait_for(lambda g: "Quit" in g["item"], "the File menu")
        time.sleep(0.2)
        w.click(center(w.read()["item"]["Quit"]))
        try:
            code = w.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            fail("File > Quit did not end the program")
        if code != 0:
            fail("the program ended with %d: %s" % (code, w.proc.stderr.read()))
        with open(layout) as f:
            text = f.read()
        if "option\tViewport\tadaptive\t1\n" not in text or "option\tViewport\ttau\t0.1\n" not in text:
            fail("the Viewport's adaptive options are not in the layout file")
        print("ok: %d levels, adaptive on, tau 2 -> 0.1 px, levels %s dollying out, near the model said, options saved"
              % (n, sorted(set(seen))))
        print("screenshots in " + out)
        return 0
    finally:
        w.quit()


if __name__ == "__main__":
    sys.exit(main())
