#!/usr/bin/env bash
# `synth_families.sh DTF`: `dtf synth --families wide` twice with one seed, once with
# `--families classic` and once without the flag (run in an empty folder, see run_elsewhere.sh).
# Prints SAME-SEED-SAME-DATA when the two wide runs match, CLASSIC-IS-DEFAULT when the classic run
# equals the plain one, WIDE-NAMES when every wide instance and every category object of the wide
# frames is named <category>_wNNNN and its index entry says "families": "wide", CHECKED at the end.
set -eu
dtf="$1"
for d in a b; do
  "$dtf" synth --out "$d" --split test --scenes 2 --per-category 2 --seed 4 --threads 1 --families wide
done
"$dtf" synth --out c --split test --scenes 2 --per-category 2 --seed 4 --threads 1 --families classic
"$dtf" synth --out p --split test --scenes 2 --per-category 2 --seed 4 --threads 1
diff -r a b && echo SAME-SEED-SAME-DATA
diff -r c p && echo CLASSIC-IS-DEFAULT
plys="$(ls a/instances/test/*.ply | wc -l)"
wide="$(ls a/instances/test/ | grep -c '^[a-z]*_w8[0-9][0-9][0-9]\.ply$' || true)"
entries="$(grep -c '"families": "wide"' a/instances/index.json || true)"
models="$(cat a/scenes/test/*_meta.txt | awk '$2 != 0 {print $3}' | sort -u)"
bad="$(echo "$models" | grep -v '_w8[0-9][0-9][0-9]$' || true)"
if [ "$plys" = 12 ] && [ "$wide" = 12 ] && [ "$entries" = 12 ] && [ -n "$models" ] && [ -z "$bad" ]; then
  echo WIDE-NAMES
else
  echo "NOT-WIDE plys=$plys wide=$wide entries=$entries models=[$models] bad=[$bad]"
fi
echo CHECKED
