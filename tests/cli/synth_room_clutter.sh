#!/usr/bin/env bash
# `synth_room_clutter.sh DTF`: `dtf synth --randomize room,clutter` twice with one seed (run in an
# empty folder, see run_elsewhere.sh). Prints SAME-SEED-SAME-FRAMES when the two runs match,
# NO-CLUTTER for a frame whose meta.txt lists no clutter_ model, CLUTTER-IN-GT when gt.json
# names one, and CHECKED at the end.
set -eu
dtf="$1"
for d in a b; do
  "$dtf" synth --out "$d" --split test --scenes 3 --per-category 1 --seed 4 --threads 1 --randomize room,clutter
done
diff -r a/scenes b/scenes && echo SAME-SEED-SAME-FRAMES
for f in a/scenes/test/*_meta.txt; do
  grep -q ' 0 clutter_' "$f" || echo "NO-CLUTTER $f"
  gt="${f%_meta.txt}_gt.json"
  if grep -q 'clutter_' "$gt"; then echo "CLUTTER-IN-GT $gt"; fi
done
echo CHECKED
