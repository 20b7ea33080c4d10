#!/usr/bin/env bash
# `make_bad_inputs.sh ASSETS OUT`: the bad inputs of the command-line checks that shell tools can
# make from the shipped assets (tests/cli.cmake):
#   OUT/set-missing-colour/scenes/test   the demo frames with one colour image removed
#   OUT/far-points.obj, OUT/three-points.obj   clouds that are not canonical / too small to fit
#   OUT/assets-cut-dtfw                  the models with field.dtfw truncated (the viewer's copy)
#   OUT/no-intrinsics/0000               a demo frame without intrinsics.json (legal: a warning)
set -eu
assets="$1" out="$2"
mkdir -p "$out"
rm -rf "$out/set-missing-colour" "$out/assets-cut-dtfw" "$out/no-intrinsics"
mkdir -p "$out/set-missing-colour/scenes/test"
cp "$assets"/demo/clean/0000_* "$assets"/demo/clean/0001_* "$out/set-missing-colour/scenes/test/"
[ -f "$assets/demo/clean/intrinsics.json" ] && cp "$assets/demo/clean/intrinsics.json" "$out/set-missing-colour/scenes/test/"
rm "$out/set-missing-colour/scenes/test/0001_color.png"
: > "$out/far-points.obj"
for i in $(seq 1 40); do echo "v $((1000 + i)) 1000 1000" >> "$out/far-points.obj"; done
printf 'v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\n' > "$out/three-points.obj"
mkdir -p "$out/assets-cut-dtfw"
cp -r "$assets/detector" "$assets/pose" "$assets/field" "$out/assets-cut-dtfw/"
head -c 5000 "$assets/field/field.dtfw" > "$out/assets-cut-dtfw/field/field.dtfw"
mkdir -p "$out/no-intrinsics"
cp "$assets"/demo/clean/0000_* "$out/no-intrinsics/"
