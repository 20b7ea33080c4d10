#!/usr/bin/env bash
# `scripts/mix-frames.sh OUT DIR...`: one NOCS-layout frame folder OUT made of the frames of every
# DIR (symbolic links, no copies), renamed with the folder's position as a letter (a0000, b0000,
# ...) so the names cannot collide. The folders must share one camera: OUT gets the first
# folder's intrinsics.json, and a different one in a later folder is an error. The shipped
# detector trains on the clean and the real-style renderings of the same scenes this way
# (assets/detector/COMMAND.md).
set -euo pipefail
out="$1"
shift
mkdir -p "$out"
letters=(a b c d e f g h)
[ $# -ge 1 ] && [ $# -le ${#letters[@]} ] || { echo "mix-frames: give 1 to ${#letters[@]} frame folders" >&2; exit 2; }
i=0
for dir in "$@"; do
  dir="$(cd "$dir" && pwd)"
  ls "$dir"/*_color.png >/dev/null 2>&1 || { echo "mix-frames: $dir: no NNNN_color.png frames" >&2; exit 1; }
  if [ -f "$dir/intrinsics.json" ]; then
    if [ ! -f "$out/intrinsics.json" ]; then cp "$dir/intrinsics.json" "$out/intrinsics.json"
    elif ! cmp -s "$dir/intrinsics.json" "$out/intrinsics.json"; then
      echo "mix-frames: $dir/intrinsics.json differs from the first folder's: frames of one folder share a camera" >&2; exit 1
    fi
  fi
  for f in "$dir"/*_*; do
    name="$(basename "$f")"
    [ "$name" = intrinsics.json ] && continue
    ln -sfn "$f" "$out/${letters[$i]}$name"
  done
  i=$((i + 1))
done
echo "mix-frames: $(ls "$out"/*_color.png | wc -l) frames in $out"
