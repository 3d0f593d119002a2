#!/usr/bin/env python3
"""The desktop application by mouse: X events from xdotool, under Xvfb.

    xvfb-run -a -s "-screen 0 1600x1000x24" tests/workbench_mouse.py build/bin/silclip [OUT_DIR]

Starts `silclip view builtin:sphere?level=4 --geometry G` (G: where the tabs and items are and
the model's state, rewritten by the program when they change) and, like a person:
  1. waits for the hulls and the forest (the panels say how far);
  2. drags across the viewport                       -> the camera orbits;
  3. clicks nine tenths along the hull slider        -> an outer hull between the original and the coarsest;
     ticks "hull edges over the viewport"            -> an option of the Hull panel, saved with the layout;
  4. clicks "Check that it encloses the original"    -> the nesting check says nested; another
                                                        level then shows no verdict until checked;
  5. clicks the Atlas tab                            -> the level is baked;
  6. File > Save the viewport as PNG                 -> silclip-*.png appears in the working folder;
     File > Export the hull as glTF (.glb)           -> silclip-*.glb appears there, a glTF file;
  6c. the nesting inspector, on a bad hull written here (the 1280-face sphere 10 % larger, every
     third vertex pulled in to 0.85):
     File > Open a hull..., types its path, Enter   -> it joins the Hull panel's list, shown;
     the Nesting tab, X-ray                         -> inspected: violation regions listed;
     clicks the first region                        -> the camera frames it (its distance changes);
     the Slice tab, drags its position slider       -> the option is saved (checked at the end);
     "outer 500", ticks "one collapse, step by step",
     clicks "one collapse on >"                     -> the level moves by one collapse;
  7. File > Open a model..., types a name, Enter     -> that model is loaded and prepared;
     opens builtin:holes3, clicks Cancel in the bar   -> its build stops: "cancelled";
     opens builtin:holes3, then another model while  -> holes3's build is cancelled: nothing of
     holes3's hulls are still being built               it is left working ("state retired 0");
  8. File > Quit                                     -> the program ends with status 0, and the
                                                        layout file holds the Hull panel's option.
Screenshots of each step go to OUT_DIR for a person to look at. Exit 0 when every step held, 1
otherwise, 77 (skipped) without xdotool.
"""
import glob
import os
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from xdo_window import Window, center, fail, grab  # noqa: E402


def main():
    if shutil.which("xdotool") is None:
        print("SKIP: xdotool not installed (apt-get install xdotool)")
        return 77
    binary = os.path.abspath(sys.argv[1])
    out = os.path.abspath(sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp(prefix="workbench-mouse-"))
    os.makedirs(out, exist_ok=True)
    for f in glob.glob(os.path.join(out, "silclip-*.png")):
        os.remove(f)

    def shot(name):  # for a person to look at; ImageMagick's import is optional
        if shutil.which("import"):
            subprocess.run(["import", "-window", "root", os.path.join(out, name)], check=False)

    w = Window([binary, "view", "builtin:sphere?level=4", "--size", "1600x1000", "--scale", "1", "--layout",
                os.path.join(out, "layout.txt"), "--reset-layout"], os.path.join(out, "geometry.txt"),
               "silclip - builtin:sphere", cwd=out)
    g = w.wait_for(lambda g: g["state"].get("ready") == "1" and "viewport" in g["item"], "the model ready", 90)
    shot("0-ready.png")

    # 2. Orbit.
    yaw = float(g["state"]["yaw"])
    vp = g["item"]["viewport"]
    c = center(vp)
    w.drag((c[0] - 80, c[1]), (c[0] + 80, c[1] + 20))
    g = w.wait_for(lambda g: abs(float(g["state"]["yaw"]) - yaw) > 0.3, "the camera orbiting")
    shot("1-orbited.png")

    # 3. The hull slider, nine tenths along its frame (its label "hull" sits right of it).
    faces0 = int(g["state"]["faces"])
    s = g["item"]["hull"]
    frame_w = (s[2] - s[0]) - 40
    w.click((s[0] + 0.9 * frame_w, (s[1] + s[3]) / 2))
    g = w.wait_for(lambda g: int(g["state"]["level"]) > 0 and int(g["state"]["faces"]) != faces0,
                   "another outer hull level")
    faces = int(g["state"]["faces"])
    if not 200 <= faces <= 5000:
        fail("nine tenths along the slider gave %d faces" % faces)
    shot("2-level.png")
    box = g["item"].get("hull edges over the viewport")
    if box is None:
        fail("no hull edges checkbox")
    w.click(center(box))
    time.sleep(0.5)  # the option is saved with the layout once the mouse is up
    g = w.read()

    # 4. The nesting check.
    button = g["item"].get("Check that it encloses the original")
    if button is None:
        fail("no nesting check button")
    w.click(center(button))
    g = w.wait_for(lambda g: g["state"].get("nested") == "yes", "the nesting check saying nested")
    shot("3-nested.png")
    # Another level: the verdict was of the old one and must not be shown for this one.
    level = g["state"]["level"]
    w.click((s[0] + 0.97 * frame_w, (s[1] + s[3]) / 2))
    g = w.wait_for(lambda g: g["state"]["level"] != level, "another level")
    if g["state"].get("nested") != "-":
        fail("the nesting verdict of the previous level is shown for this one: " + g["state"].get("nested", "?"))

    # 5. The Atlas tab: the level is baked.
    w.click(grab(g["tab"]["Atlas"]))
    g = w.wait_for(lambda g: g["state"].get("baked") == "yes", "the bake")
    shot("4-atlas.png")

    # 6. File > Save the viewport as PNG.
    w.click(center(g["item"]["File"]))
    g = w.wait_for(lambda g: "Save the viewport as PNG" in g["item"], "the File menu")
    time.sleep(0.2)  # the menu is drawn (and takes clicks) from its second frame
    g = w.read()
    w.click(center(g["item"]["Save the viewport as PNG"]))
    g = w.wait_for(lambda g: g["state"].get("saved", "").startswith("saved "), "the viewport saved")
    saved = os.path.join(out, g["state"]["saved"][len("saved "):])
    if not os.path.isfile(saved) or os.path.getsize(saved) < 1000:
        fail("no image at " + saved)
    shot("5-saved.png")

    # 6b. File > Export the hull as glTF (.glb): the level is baked already, so it is written at once.
    w.click(center(g["item"]["File"]))
    g = w.wait_for(lambda g: "Export the hull as glTF (.glb)" in g["item"], "the File menu")
    time.sleep(0.2)
    w.click(center(w.read()["item"]["Export the hull as glTF (.glb)"]))
    # "exporting PATH" while the worker writes it, then "saved PATH".
    g = w.wait_for(lambda g: g["state"].get("saved", "").startswith("saved ") and g["state"]["saved"].endswith(".glb"),
                   "the glTF exported")
    exported = os.path.join(out, g["state"]["saved"][len("saved "):])
    with open(exported, "rb") as f:
        if f.read(4) != b"glTF":
            fail("no binary glTF at " + exported)

    # 6c. The nesting inspector. A bad hull: the original itself (silclip hull with as many faces
    # as it has writes it) made 10 % larger with every third vertex at radius 0.85.
    hull_path = os.path.join(out, "bad-hull.obj")
    subprocess.run([binary, "hull", "builtin:sphere?level=3", "--faces", "1280", "-o", hull_path], check=True,
                   stdout=subprocess.DEVNULL)
    lines, k = [], 0
    with open(hull_path) as f:
        for line in f:
            if line.startswith("v "):
                x, y, z = map(float, line.split()[1:4])
                r = (x * x + y * y + z * z) ** 0.5
                q = (0.85 if k % 3 == 0 else 1.1) / r
                line = "v %.9g %.9g %.9g\n" % (x * q, y * q, z * q)
                k += 1
            lines.append(line)
    with open(hull_path, "w") as f:
        f.writelines(lines)
    # File > an item with a path field: click the item, the field, type the path, Enter.
    def open_from_file_menu(menu_item, field, path, delay):
        w.click(center(w.read()["item"]["File"]))
        w.wait_for(lambda g: menu_item in g["item"], "the File menu")
        time.sleep(0.2)
        w.click(center(w.read()["item"][menu_item]))
        w.wait_for(lambda g: field in g["item"], "the dialog of " + menu_item)
        time.sleep(0.2)
        w.click(center(w.read()["item"][field]))
        time.sleep(0.2)
        subprocess.run(["xdotool", "type", "--delay", str(delay), path], check=True)
        subprocess.run(["xdotool", "key", "Return"], check=True)

    open_from_file_menu("Open a hull...", "hull path", hull_path, 20)
    g = w.wait_for(lambda g: g["state"].get("external", "").startswith("0 of 1"), "the hull opened and shown", 30)
    w.click(grab(g["tab"]["Nesting"]))
    g = w.wait_for(lambda g: "X-ray" in g["item"], "the Nesting panel")
    w.click(center(g["item"]["X-ray"]))
    g = w.wait_for(lambda g: g["state"].get("inspected", "-").endswith("regions") and
                   not g["state"]["inspected"].startswith("0 "), "the inspection finding regions", 60)
    shot("5b-xray.png")
    first = [k for k in g["item"] if k.startswith("#1 ")]
    if not first:
        fail("no violation listed")
    distance = g["state"]["distance"]
    w.click(center(g["item"][first[0]]))
    g = w.wait_for(lambda g: g["state"]["distance"] != distance, "the camera framing the violation")
    w.click(grab(g["tab"]["Slice"]))
    g = w.wait_for(lambda g: "position" in g["item"] and "section view" in g["item"], "the Slice panel")
    p = g["item"]["position"]
    w.drag((p[0] + 0.5 * (p[2] - p[0] - 60), (p[1] + p[3]) / 2), (p[0] + 0.2 * (p[2] - p[0] - 60), (p[1] + p[3]) / 2))
    time.sleep(0.5)
    shot("5c-slice.png")
    g = w.read()
    w.click(center(g["item"]["outer 500"]))
    g = w.wait_for(lambda g: g["state"].get("external", "").startswith("-1"), "a built level again")
    g = w.wait_for(lambda g: "one collapse, step by step" in g["item"], "the Nesting panel's collapse box")
    w.click(center(g["item"]["one collapse, step by step"]))
    g = w.wait_for(lambda g: "one collapse on >" in g["item"], "the collapse view")
    level = int(g["state"]["level"])
    w.click(center(g["item"]["one collapse on >"]))
    g = w.wait_for(lambda g: int(g["state"]["level"]) == level + 1, "one collapse on")
    shot("5d-collapse.png")

    # 7. File > Open a model...: type another model's name, Enter.
    def open_model(name):
        open_from_file_menu("Open a model...", "path", name, 40)

    open_model("builtin:sphere?level=3")
    g = w.wait_for(lambda g: g["state"].get("model") == "builtin:sphere?level=3" and g["state"].get("ready") == "1",
                   "the other model open and ready", 90)
    shot("6-opened.png")

    # 7b. A model replaced while its hulls are still being built: its build is cancelled, so it
    # is freed at once (holes3's hulls and forest take half a minute and more here).
    open_model("builtin:holes3")
    g = w.wait_for(lambda g: g["state"].get("model") == "builtin:holes3" and "Cancel" in g["item"],
                   "holes3 open, building", 60)
    w.click(center(g["item"]["Cancel"]))
    w.wait_for(lambda g: g["state"].get("status") == "cancelled", "the build cancelled by its button", 10)
    open_model("builtin:holes3")
    w.wait_for(lambda g: g["state"].get("model") == "builtin:holes3" and g["state"].get("status") != "cancelled",
               "holes3 open again", 60)
    open_model("builtin:sphere?level=2")
    g = w.wait_for(lambda g: g["state"].get("model") == "builtin:sphere?level=2" and g["state"].get("ready") == "1",
                   "the sphere open and ready", 90)
    t0 = time.time()
    # Cancelled, it stops at the next check of its build (the setup before the first check may
    # take a second or two on a loaded machine); uncancelled, holes3's hulls and forest take half
    # a minute or more here, well beyond this wait.
    g = w.wait_for(lambda g: g["state"].get("retired") == "0", "holes3's cancelled build to stop", 10)
    cancelled_after = time.time() - t0

    # 8. File > Quit.
    w.click(center(g["item"]["File"]))
    g = w.wait_for(lambda g: "Quit" in g["item"], "the File menu")
    time.sleep(0.2)
    w.click(center(w.read()["item"]["Quit"]))
    try:
        code = w.proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        w.quit()
        fail("File > Quit did not end the program")
    if code != 0:
        fail("the program ended with %d: %s" % (code, w.proc.stderr.read()))
    with open(os.path.join(out, "layout.txt")) as f:
        layout = f.read()
        if "option\tHull\thull_edges\t1\n" not in layout:
            fail("the Hull panel's ticked option is not in the layout file")
        if "option\tSlice\tat\t" not in layout or "option\tSlice\tat\t500\n" in layout:
            fail("the Slice panel's dragged position is not in the layout file")
    print("ok: orbited, moved to %d faces, nested, baked, saved %s, exported %s, opened a hull, X-ray, framed a "
          "violation, dragged the slice, stepped a collapse, opened another model, "
          "cancelled holes3's build, replaced holes3 while building (freed %.1f s after), quit, option saved" %
          (faces, os.path.basename(saved), os.path.basename(exported), cancelled_after))
    print("screenshots in " + out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
