#!/bin/sh
# The viewer's real window driven by X input events: viewer_gui.py inside a virtual X display.
# usage: viewer_gui.sh VIEWER DEMO_FRAMES_FOLDER WORKDIR FRAME_SLEEP_MS SOURCE_DIR
# Exits 77 (ctest: skipped) when xvfb-run, xdotool or python3 is missing.
for tool in xvfb-run xdotool python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then
    echo "SKIP: $tool is not installed (scripts/debian-packages.txt lists it): the viewer GUI test needs it"
    exit 77
  fi
done
here=$(dirname "$0")
exec xvfb-run -a -s "-screen 0 1280x800x24" python3 "$here/viewer_gui.py" "$@"
