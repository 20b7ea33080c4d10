#!/usr/bin/env bash
# `make_bad_frames.sh ASSETS OUT`: copies of demo frame 0000 (each with the demo's intrinsics.json
# unless said otherwise) whose files cannot be what they claim, for tests/cli_bad_input2.cmake:
#   OUT/photo-depth/0000      the colour image under the depth file's name
#   OUT/fifo-depth/0000       the depth file is a FIFO (a reader that opens it blocks)
#   OUT/urandom-depth/0000    the depth file is a link to /dev/urandom (endless bytes)
#   OUT/folder-intrinsics/0000   intrinsics.json is a folder
#   OUT/loop-intrinsics/0000     intrinsics.json is a link to itself
#   OUT/metrics/{gt,pred}.json   copies of tests/data/metrics, so a test that overwrites one
#                                damages nothing in the source tree
set -eu
assets="$1" out="$2"
demo="$assets/demo/clean"
mkdir -p "$out"
for case in photo-depth fifo-depth urandom-depth folder-intrinsics loop-intrinsics; do
  rm -rf "${out:?}/$case"
  mkdir -p "$out/$case"
  cp "$demo"/0000_* "$out/$case/"
  cp "$demo/intrinsics.json" "$out/$case/"
done
cp "$demo/0000_color.png" "$out/photo-depth/0000_depth.png"
rm "$out/fifo-depth/0000_depth.png" && mkfifo "$out/fifo-depth/0000_depth.png"
rm "$out/urandom-depth/0000_depth.png" && ln -s /dev/urandom "$out/urandom-depth/0000_depth.png"
rm "$out/folder-intrinsics/intrinsics.json" && mkdir "$out/folder-intrinsics/intrinsics.json"
rm "$out/loop-intrinsics/intrinsics.json" && ln -s intrinsics.json "$out/loop-intrinsics/intrinsics.json"
rm -rf "$out/metrics" && mkdir -p "$out/metrics"
cp "$(dirname "$0")/../data/metrics/gt.json" "$(dirname "$0")/../data/metrics/pred.json" "$out/metrics/"
