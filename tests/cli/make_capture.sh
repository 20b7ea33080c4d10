#!/usr/bin/env bash
# `make_capture.sh ASSETS OUT`: a user's own capture, made from the demo's frame 0000 with its
# annotations (mask, meta, coord, gt) left out, for tests/cli_capture.cmake:
#   OUT/bare/0000_{color,depth}.png, OUT/bare/intrinsics.json    the NOCS naming
#   OUT/mine/rgb.png, OUT/mine/depth.png                          names of the user's own, no intrinsics.json
#   OUT/eval/scenes/test/0000_{color,depth}.png, intrinsics.json  a data set split without ground truth
#   OUT/eval-no-gt/scenes/test/0000_*                             masks and meta, but no gt.json
set -eu
assets="$1" out="$2"
demo="$assets/demo/clean"
rm -rf "${out:?}"
mkdir -p "$out/bare" "$out/mine" "$out/r_prefix" "$out/r_files" "$out/r_mine" "$out/r_full" "$out/eval/scenes/test" "$out/eval-no-gt/scenes/test"
for d in "$out/bare" "$out/eval/scenes/test"; do
  cp "$demo/0000_color.png" "$demo/0000_depth.png" "$demo/intrinsics.json" "$d/"
done
cp "$demo/0000_color.png" "$out/mine/rgb.png"
cp "$demo/0000_depth.png" "$out/mine/depth.png"
cp "$demo"/0000_color.png "$demo"/0000_depth.png "$demo"/0000_mask.png "$demo"/0000_meta.txt "$demo/intrinsics.json" \
  "$out/eval-no-gt/scenes/test/"
