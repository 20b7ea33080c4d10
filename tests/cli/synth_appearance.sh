#!/usr/bin/env bash
# `synth_appearance.sh DTF`: `dtf synth --randomize appearance` twice with one seed and once plain
# (run in an empty folder, see run_elsewhere.sh). Prints SAME-SEED-SAME-FRAMES when the two
# randomised runs match, COLOUR-UNCHANGED / GROUND-TRUTH-CHANGED for a file that breaks the rule
# (against the plain run only the colour pictures change, every one of them), CHECKED at the end.
set -eu
dtf="$1"
for d in a b; do
  "$dtf" synth --out "$d" --split test --scenes 2 --per-category 1 --seed 4 --threads 1 --randomize appearance
done
"$dtf" synth --out p --split test --scenes 2 --per-category 1 --seed 4 --threads 1
diff -r a/scenes b/scenes && echo SAME-SEED-SAME-FRAMES
for f in p/scenes/test/*; do
  n="$(basename "$f")"
  case "$n" in
    *_color.png) if cmp -s "$f" "a/scenes/test/$n"; then echo "COLOUR-UNCHANGED $n"; fi ;;
    *) cmp -s "$f" "a/scenes/test/$n" || echo "GROUND-TRUTH-CHANGED $n" ;;
  esac
done
echo CHECKED
