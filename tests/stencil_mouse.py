#!/usr/bin/env python3
"""The Stencil and Contours panels' step-through by mouse and keys: X events from xdotool, under Xvfb.

    xvfb-run -a -s "-screen 0 1600x1000x24" tests/stencil_mouse.py build/bin/silclip [OUT_DIR]

Starts `silclip view builtin:sphere?level=4 --geometry G` (G: where the items are; the panels log
where their step-through stands as an item "stencil step P/T stage S") and, like a person:
  1. waits for the model, clicks the Stencil tab       -> the winding buffer after the last fan;
  2. clicks ">|"                                      -> the last step, the final frame (stage 4);
     clicks ">" there                                 -> it stays at the end;
  3. clicks "|<"                                      -> step 1, the first contour (stage 0);
     clicks "<" there                                 -> it stays at the start;
  4. PageDown, then PageUp with the mouse on the panel -> step 2, then step 1 again;
  5. clicks "Play"                                    -> the steps advance by themselves and stop
                                                         at the end; Space there starts again
                                                         from the start, Space pauses;
  6. the Contours tab, ticks "step through", PageDown -> its own step 2, the Stencil panel's
     with the mouse over it                              stays.
Screenshots of each step go to OUT_DIR for a person to look at. Exit 0 when every step held, 1
otherwise, 77 (skipped) without xdotool.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdo_window import Window, center, fail, grab, xdo  # noqa: E402


def step_of(g, panel):
    """(position, total, stage) of a panel's step-through from its logged item, or None."""
    for label in g["item"]:
        m = re.match(panel + r" step (\d+)/(\d+) stage (\d+)$", label)
        if m:
            return tuple(int(v) for v in m.groups())
    return None


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = os.path.abspath(sys.argv[1])
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="stencil-mouse-"))
    os.makedirs(out, exist_ok=True)

    def shot(name):  # for a person to look at; ImageMagick's import is optional
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out, name)], check=False)

    w = Window([binary, "view", "builtin:sphere?level=4", "--size", "1600x1000", "--scale", "1", "--layout",
                os.path.join(out, "layout.txt"), "--reset-layout"], os.path.join(out, "geometry.txt"),
               "silclip - builtin:sphere", cwd=out)
    try:
        g = w.wait_for(lambda g: g["state"].get("ready") == "1" and "viewport" in g["item"], "the model ready", 90)

        # 1. The Stencil tab: at first the winding buffer after the last fan (stage 2, the fans).
        w.click(grab(g["tab"]["Stencil"]))
        g = w.wait_for(lambda g: step_of(g, "stencil") is not None, "the Stencil panel's step-through")
        pos, total, stage = step_of(g, "stencil")
        if stage != 2 or total < 5 or pos != total - 2:
            fail("the Stencil panel opened at step %d/%d stage %d, not after the last fan" % (pos, total, stage))
        shot("0-fans.png")

        def click_and_wait(label, want, what):
            w.click(center(w.read()["item"][label]))
            return w.wait_for(lambda g: step_of(g, "stencil")[0] == want, what)

        # 2. To the end, and one step on there: it stays.
        g = click_and_wait("stencil end", total, "the last step")
        if step_of(g, "stencil")[2] != 4:
            fail("the last step is not the final frame: %s" % (step_of(g, "stencil"),))
        shot("1-final.png")
        w.click(center(g["item"]["stencil on"]))
        time.sleep(0.3)
        if step_of(w.read(), "stencil")[0] != total:
            fail("one step on at the end moved it")

        # 3. To the start, and one step back there: it stays.
        g = click_and_wait("stencil start", 1, "the first step")
        if step_of(g, "stencil")[2] != 0:
            fail("the first step is not the first contour: %s" % (step_of(g, "stencil"),))
        w.click(center(g["item"]["stencil back"]))
        time.sleep(0.3)
        if step_of(w.read(), "stencil")[0] != 1:
            fail("one step back at the start moved it")
        shot("2-first-contour.png")

        # 4. The keys, with the mouse over the panel's picture.
        w.move(*center(g["item"]["stencil step 1/%d stage 0" % total]))
        xdo("key", "Next")  # PageDown
        w.wait_for(lambda g: step_of(g, "stencil")[0] == 2, "PageDown: one step on")
        xdo("key", "Prior")  # PageUp
        w.wait_for(lambda g: step_of(g, "stencil")[0] == 1, "PageUp: one step back")

        # 5. Play: it advances by itself and stops at the end; Space restarts and pauses.
        w.click(center(w.read()["item"]["stencil play"]))
        w.wait_for(lambda g: step_of(g, "stencil")[0] > 1, "play moving on", 10)
        g = w.wait_for(lambda g: step_of(g, "stencil")[0] == total and "stencil play" in g["item"], "play stopping at the end",
                       30)
        shot("3-played.png")
        xdo("key", "space")
        w.wait_for(lambda g: "stencil pause" in g["item"] and step_of(g, "stencil")[0] < total, "Space: playing from the start")
        xdo("key", "space")
        g = w.wait_for(lambda g: "stencil play" in g["item"], "Space: paused")
        paused_at = step_of(g, "stencil")[0]
        time.sleep(0.6)
        if step_of(w.read(), "stencil")[0] != paused_at:
            fail("paused, it still moved")

        # 6. The Contours panel's own step-through.
        w.click(grab(w.read()["tab"]["Contours"]))
        g = w.wait_for(lambda g: "step through" in g["item"], "the Contours panel")
        w.click(center(g["item"]["step through"]))
        g = w.wait_for(lambda g: step_of(g, "contours") is not None, "the Contours step-through")
        if step_of(g, "contours")[0] != 1:
            fail("the Contours step-through did not start at its first contour: %s" % (step_of(g, "contours"),))
        # PageDown over it steps it, not the Stencil panel behind the mouse's back.
        label = [r for r in g["item"] if r.startswith("contours step ")][0]
        w.move(*center(g["item"][label]))
        xdo("key", "Next")
        g = w.wait_for(lambda g: step_of(g, "contours")[0] == 2, "PageDown over the Contours panel")
        if step_of(g, "stencil")[0] != paused_at:
            fail("PageDown over the Contours panel stepped the Stencil panel too")
        shot("4-contours.png")
    finally:
        w.quit()
    print("stencil_mouse: every step held")
    return 0


if __name__ == "__main__":
    sys.exit(main())
