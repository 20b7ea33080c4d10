#!/usr/bin/env bash
# `scripts/screenshots.sh DATA DATA_REAL FIELD_DATA`: remake the pictures in screenshots/ that
# depend on the shipped models (assets/field, assets/detector, assets/pose), after retraining one.
#   DATA        clean test scenes:      dtf synth --out DATA --split test --scenes 20 --views 4 --seed 2
#   DATA_REAL   real-style test scenes: the same with --style real
#   FIELD_DATA  field test instances:   dtf synth instances --out FIELD_DATA --split test --per-category 5 --seed 1
# `scripts/screenshots.sh --viewer`: only the viewer's pictures (screenshots/viewer_*.png), which
# need nothing but the bundled demo and models: after a change to the viewer's look.
# The window picture (viewer_detect.png) needs xvfb-run; without it that one is skipped.
# The pictures of shapes and frames are made by `dtf shapes sheet` and `dtf synth sheet`.
set -euo pipefail
viewer_only=0
if [ $# -eq 1 ] && [ "$1" = --viewer ]; then
  viewer_only=1
else
  [ $# -eq 3 ] || { echo "usage: scripts/screenshots.sh DATA DATA_REAL FIELD_DATA | --viewer" >&2; exit 2; }
  data="$1" real="$2" fielddata="$3"
fi
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
dtf=build/app/dtf viewer=build/app/dtf-viewer out=screenshots
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=1
# The viewer keeps recent files and window settings in XDG_CONFIG_HOME: keep the user's untouched.
export XDG_CONFIG_HOME="$tmp/config"

if [ "$viewer_only" = 0 ]; then
# 128^3: at 64^3 the thin bowl walls and laptop lids fall between grid points and show stripes
"$dtf" field pictures --field assets/field/model --data "$fielddata" --split test --res 128 --out "$out" --threads 2
"$dtf" detect --frame "$data/scenes/test/0010" --out "$tmp/r.json" --no-pose --overlay "$out/detector.png" --threads 2
"$dtf" detect --frame "$data/scenes/test/0052" --out "$tmp/r.json" --boxes "$out/pose_clean.png" --threads 2
"$dtf" detect --frame "$real/scenes/test/0052" --out "$tmp/r.json" --boxes "$out/pose_real.png" --threads 2
fi

# The viewer at its default size (1280x800), headless.
"$viewer" --headless --frame assets/demo/clean/0001 --select 0 --screenshot "$out/viewer_frame_boxes.png"
"$viewer" --headless --frame assets/demo/real/0001 --image depth --screenshot "$out/viewer_depth.png"
# A frame that is not there: the error popup (the run exits 1, as a scripted run must).
"$viewer" --headless --frame assets/demo/clean/0009 --screenshot "$out/viewer_open_error.png" >/dev/null 2>&1 || true

"$viewer" --headless --frame assets/demo/clean/0001 --detect --select 0 --edit object:0 --view shape \
  --panel editor objects --screenshot "$out/viewer_code_editor.png"
"$viewer" --headless --frame assets/demo/clean/0000 --interp mug_0000,mug_0003,0.5 --offsets --slice 0 \
  --view shape --panel interp --screenshot "$out/viewer_interpolation.png"
# The file browser on the demo's frames; a held-out real scan (never trained on) fitted by the
# wide field in the shape view; the history after a scripted edit; a transparent, 4x supersampled
# 3D view from a camera given as JSON; the UI at twice the scale.
"$viewer" --headless --browse assets/demo/clean/0001 --screenshot "$out/viewer_file_browser.png"
"$viewer" --headless --field assets/field_wide/model --mesh assets/real_scans/mug_green_cup.ply --mesh-category mug \
  --screenshot "$out/viewer_user_mesh.png" >/dev/null
"$viewer" --headless --edit mug --edit-steps pc1=1.5,pc2=-1,template=bowl,pc1=-0.5 --undo 1 --view shape \
  --panel editor history --screenshot "$out/viewer_history.png"
"$viewer" --headless --frame assets/demo/clean/0000 --detect --select 0 --screenshot-scope view --transparent --supersample 4 \
  --camera '{"view":"scene","target":[0,0.05,0.85],"distance":0.9,"yaw_deg":35,"pitch_deg":30}' \
  --screenshot "$out/viewer_transparent_view.png"
"$viewer" --headless --frame assets/demo/clean/0001 --ui-scale 2 --size 1920x1200 --screenshot "$out/viewer_ui_scale_2.png"
if command -v xvfb-run >/dev/null; then
  # The real window (GLFW on X), not the offscreen renderer: what a user sees after pressing D.
  xvfb-run -a -s "-screen 0 1280x800x24" "$viewer" --frame assets/demo/clean/0000 --detect --select 1 \
    --frames 90 --screenshot "$out/viewer_detect.png"
else
  echo "screenshots: xvfb-run not found, viewer_detect.png left as it is" >&2
fi
echo "screenshots: written to $out/ (look at them)"
