#!/usr/bin/env bash
# `same_detect_objects.sh A.json B.json [...]`: passes when every `dtf detect` RESULT.json given
# lists the same objects, byte for byte (the "objects" array; the timings and the frame's name may
# differ), with at least one object, and the same mask files beside them.
set -eu
objects() { sed -n '/^  "objects": \[/,/^  \]/p' "$1"; }
first="$1"
shift
count=$(objects "$first" | grep -c '"category"' || true)
echo "$first: $count object(s)"
if [ "$count" -eq 0 ]; then echo "FAIL: no object in $first"; exit 1; fi
for other in "$@"; do
  if ! diff <(objects "$first") <(objects "$other") > /dev/null; then
    echo "FAIL: $other lists other objects than $first:"
    diff <(objects "$first") <(objects "$other") | head -20
    exit 1
  fi
  for k in $(seq 0 $((count - 1))); do
    a="$(dirname "$first")/$(basename "$first" .json)_mask_$k.png"
    b="$(dirname "$other")/$(basename "$other" .json)_mask_$k.png"
    if ! cmp -s "$a" "$b"; then echo "FAIL: $b differs from $a"; exit 1; fi
  done
  echo "$other: the same $count object(s)"
done
echo "ok"
