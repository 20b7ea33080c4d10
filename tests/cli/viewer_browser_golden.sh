#!/usr/bin/env bash
# `viewer_browser_golden.sh VIEWER ASSETS GOLDEN OUT.png PYTHON3`: the file browser panel of the real
# program, headless, on a folder made from the demo frames, against its golden picture
# (tests/cli/compare_png.py). The folder sits at a fixed path, since its path shows in the
# breadcrumbs (frame 0001 is selected); when another user's leftover holds it, the test skips (status 77).
set -eu
viewer="$1" assets="$2" golden="$3" out="$4" python="$5"
dir=/tmp/dtf_viewer_browser
if [ -e "$dir" ] && [ ! -O "$dir" ]; then echo "$dir belongs to another user: skipped"; exit 77; fi
rm -rf "$dir"
demo="$assets/demo/clean"
mkdir -p "$dir/frames" "$dir/dataset/scenes/test" "$dir/capture" "$dir/notes"
# Here: three annotated frames, one bare capture, a mesh and a file that is none of these.
cp "$demo"/000[0-2]_* "$demo/intrinsics.json" "$dir/"
cp "$demo/0003_color.png" "$demo/0003_depth.png" "$dir/"
cp "$assets/demo/instances/test/mug_8000.ply" "$dir/mug_scan.ply"
echo "not a frame" > "$dir/notes.txt"
# Folders of each kind: frames, a data set root, a capture, one with nothing to open.
cp "$demo"/000[0-1]_* "$demo/intrinsics.json" "$dir/frames/"
cp "$demo"/0000_* "$demo/intrinsics.json" "$dir/dataset/scenes/test/"
cp "$demo/0000_color.png" "$demo/0000_depth.png" "$demo/intrinsics.json" "$dir/capture/"
mkdir -p "$(dirname "$out")"
rm -f "$out"
"$viewer" --headless --no-demo --frames 3 --size 900x600 --panel browser --browse "$dir/0001" --screenshot "$out"
"$python" "$(dirname "$0")/compare_png.py" "$golden" "$out"
