#!/usr/bin/env bash
# `installed_programs.sh CMAKE BUILD FRAME`: installs BUILD into a fresh prefix (cmake --install)
# and runs the installed `dtf detect` and the installed headless viewer's Detect on FRAME, both
# from another fresh folder, checking that they read the prefix's share/dtf/assets.
set -eu
cmake="$1" build="$2" frame="$3"
prefix="$(mktemp -d)"
work="$(mktemp -d)"
trap 'rm -rf "$prefix" "$work"' EXIT
"$cmake" --install "$build" --prefix "$prefix" > /dev/null
cd "$work"
"$prefix/bin/dtf" detect --frame "$frame" --out r.json --threads 1
grep -q "\"model\": \"$prefix/share/dtf/assets/detector\"" r.json || { echo "FAIL: r.json's model is not the installed one"; grep '"model"' r.json; exit 1; }
# --detect fails (exit 1, "No assets folder found") unless the viewer finds the models.
"$prefix/bin/dtf-viewer" --headless --frames 1 --size 320x200 --detect --screenshot v.png "$frame"
test -s v.png
echo "installed programs read $prefix/share/dtf/assets"
