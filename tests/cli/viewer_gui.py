#!/usr/bin/env python3
"""Drives dtf-viewer's real window with X input events (xdotool) and checks what each did through
the viewer's --state-out JSON. Run inside an X display (viewer_gui.sh starts xvfb-run).

usage: viewer_gui.py VIEWER DEMO_FRAMES_FOLDER WORKDIR FRAME_SLEEP_MS SOURCE_DIR
Prints one line per step with its time; exits 0 when every step that ran passed."""
import json
import os
import shutil
import subprocess
import sys
import time

viewer, demo, work = (os.path.abspath(a) for a in sys.argv[1:4])
sleep_ms, source = int(sys.argv[4]), sys.argv[5]
STATE = os.path.join(work, "state.json")
STEP_TIMEOUT = 60.0


def fail(message):
    print("FAIL: " + message, flush=True)
    if os.path.exists(STATE):
        print("last state: " + open(STATE).read()[:3000], flush=True)
    if proc.poll() is None:
        proc.kill()
    sys.exit(1)


def state():
    try:
        with open(STATE) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def wait_for(what, predicate, timeout=STEP_TIMEOUT):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if proc.poll() is not None:
            fail(f"{what}: the viewer exited with status {proc.returncode}")
        s = state()
        if s is not None and predicate(s):
            return s
        time.sleep(0.05)
    fail(f"{what}: not seen within {timeout:.0f} s")


def settled(what, predicate):
    """The state once `predicate` holds and the widget rectangles stopped moving: a panel that has
    just opened is laid out over a frame or two, and a click aimed at the first frame's rectangle
    would miss on a slow machine."""
    s = wait_for(what, predicate)
    while True:
        time.sleep(0.05 + 3 * sleep_ms / 1000)
        again = wait_for(what, predicate)
        if again["items"] == s["items"]:
            return again
        s = again


def xdo(*args):
    subprocess.run(["xdotool", *[str(a) for a in args]], check=True)


def centre(item):
    x, y, w, h = item
    return int(x + w / 2), int(y + h / 2)


step_start = [time.monotonic()]
timings = []


def step(name):
    now = time.monotonic()
    timings.append((name, now - step_start[0]))
    print(f"step {name}: {now - step_start[0]:.2f} s", flush=True)
    step_start[0] = now


shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.symlink(os.path.abspath(demo), os.path.join(work, "d"))  # a short path to type
env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(work, "config"))
begin = time.monotonic()
proc = subprocess.Popen([viewer, "--no-demo", "--size", "1100x760", "--state-out", STATE,
                         "--frame-sleep-ms", str(sleep_ms)], cwd=work, env=env)
s = wait_for("the first frame", lambda s: s.get("frame", 0) >= 1)
wid = subprocess.run(["xdotool", "search", "--sync", "--name", "^dtf-viewer$"], check=True,
                     capture_output=True, text=True).stdout.split()[0]
xdo("windowmove", "--sync", wid, 0, 0)
xdo("windowfocus", "--sync", wid)
step("start")


def at(x, y):  # window coordinates -> the screen's (the window is at 0, 0)
    return x, y


# Quick taps between two frames: each one counts (3 taps of G flip the grid 3 times).
grid = s["layers"]["grid"]
xdo("key", "--delay", 10, "g", "g", "g")
s = wait_for("three taps of G", lambda s: s["layers"]["grid"] != grid)
time.sleep(0.5 + 3 * sleep_ms / 1000)
if state()["layers"]["grid"] == grid:
    fail("three taps of G toggled the grid an even number of times")
step("three quick taps of G")

# Open a frame: type its path in the Frame panel's box.
s = settled("the path box", lambda s: "frame.path" in s["items"])
x, y = centre(s["items"]["frame.path"])
xdo("mousemove", *at(x, y), "click", 1)
xdo("type", "--delay", 20, "d/0000")
xdo("key", "Return")
s = wait_for("the frame open", lambda s: s["scene_open"] and s["frame_prefix"].endswith("0000"))
step("open a frame (typed path)")

# Detect: one quick tap of D.
xdo("key", "d")
s = wait_for("Detect's objects", lambda s: s["predictions"] > 0 and not s["detecting"], timeout=240)
s = settled("the panels after Detect", lambda s: s["predictions"] > 0)  # the table grows: the view band moves
step(f"detect (one tap of D, {s['predictions']} objects)")

# Click an object in the 3D view, the pointer arriving from far away in the same instant: the
# camera must not turn (a click is not a drag), and the object is selected.
left, right = s["view_band"]
target = None
for k, p in enumerate(s["predictions_on_screen"]):
    if p and left + 20 < p[0] < right - 20 and 60 < p[1] < 700:
        target = k, int(p[0]), int(p[1])
        break
if target is None:
    fail("no detection shows between the panels to click")
camera = s["camera"]
clicks = s["clicks"]
xdo("mousemove", 5, 740, "mousemove", target[1], target[2], "click", 1)
s = wait_for("the click", lambda s: s["clicks"] > clicks)
time.sleep(0.3 + sleep_ms / 1000)
s = state()
if s["camera"] != camera:
    fail(f"a click turned the camera: {camera} -> {s['camera']}")
picking = os.path.exists(os.path.join(source, "app/viewer/picking.cpp"))
if picking:
    s = wait_for("the clicked object selected", lambda s: s["selected_prediction"] == target[0], timeout=10)
    step(f"click detection {target[0]} in the 3D view: selected, camera unchanged")
else:
    step("click in the 3D view: camera unchanged (no picking in the tree)")
    s = wait_for("the table row", lambda s: f"objects.prediction{target[0]}" in s["items"])
    xdo("mousemove", *centre(s["items"][f"objects.prediction{target[0]}"]), "click", 1)
    s = wait_for("the row selected", lambda s: s["selected_prediction"] == target[0])
    step(f"click detection {target[0]}'s table row: selected")

# Edit its code (E), drag the first PCA slider.
xdo("key", "e")
s = settled("the code editor", lambda s: s["editor"]["active"] and s["view"] == "shape" and "editor.pc1" in s["items"])
code = s["editor"]["code"]
x, y, w, h = s["items"]["editor.pc1"]
xdo("mousemove", int(x + w * 0.5), int(y + h / 2), "mousedown", 1)
for f in (0.6, 0.7, 0.8, 0.9):
    xdo("mousemove", int(x + w * f), int(y + h / 2))
    time.sleep(0.02)
xdo("mouseup", 1)
s = wait_for("the code changed by the slider", lambda s: s["editor"]["code"] != code)
step("drag a code slider")

if "undo_depth" in s:
    xdo("key", "ctrl+z")
    s = wait_for("ctrl-Z restoring the code", lambda s: s["editor"]["code"] == code)
    step("ctrl-Z: code restored")
else:
    print("step ctrl-Z: skipped (no undo_depth in the state: undo not in the tree)", flush=True)

# Back to the scene (Tab), orbit by a drag, copy the camera, orbit again, paste it back.
xdo("key", "Tab")
s = settled("the scene view", lambda s: s["view"] == "scene")
left, right = s["view_band"]
mx, my = int((left + right) / 2), 380
camera = s["camera"]
xdo("mousemove", mx, my, "mousedown", 1)
for dx in (10, 30, 60, 90):
    xdo("mousemove", mx + dx, my)
    time.sleep(0.02)
xdo("mouseup", 1)
s = wait_for("the drag orbiting", lambda s: s["camera"]["yaw"] != camera["yaw"])
step("orbit by a drag")
if "camera_json" in s:
    copied = s["camera"]
    xdo("key", "ctrl+c")
    time.sleep(0.3 + 2 * sleep_ms / 1000)
    xdo("mousemove", mx, my, "mousedown", 1)
    for dx in (-10, -40, -80):
        xdo("mousemove", mx + dx, my + 20)
        time.sleep(0.02)
    xdo("mouseup", 1)
    wait_for("the second orbit", lambda s: s["camera"] != copied)
    xdo("key", "ctrl+v")
    s = wait_for("ctrl-V restoring the camera", lambda s: all(
        abs(s["camera"][k] - copied[k]) < 1e-3 for k in ("yaw", "pitch", "distance")))
    step("ctrl-C / ctrl-V the camera")
else:
    print("step ctrl-C / ctrl-V: skipped (no camera_json in the state: camera copy not in the tree)", flush=True)

xdo("key", "Escape")
try:
    rc = proc.wait(timeout=30)
except subprocess.TimeoutExpired:
    fail("Esc did not quit within 30 s")
if rc != 0:
    fail(f"the viewer exited with status {rc}")
step("Esc quits, status 0")
print(f"viewer GUI test (--frame-sleep-ms {sleep_ms}): passed in {time.monotonic() - begin:.1f} s", flush=True)
