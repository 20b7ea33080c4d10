#!/usr/bin/env bash
# `dtf prepare nocs` through the real command line on a fixture tree in the published layouts
# (tests/tools/nocs_fixture_tree.cpp): `prepare_nocs.sh STEP DTF FIXTURE_TOOL ASSETS WORK`, one
# ctest per STEP (tests/cli_prepare.cmake):
#   setup          the fixture tree (12 frames per split) and a copy with one broken mask
#   end_to_end     CAMERA + REAL prepared: layout, counts, colour copied, sources.txt, sizes
#   resume         a second run (and one with fewer --max-frames) prepares nothing, rewrites no
#                  file and says so
#   threads        --threads 1 gives the same files as --threads 2
#   broken_frame   a frame with a truncated mask and a model without faces are named and skipped;
#                  the run goes on, exit 0
#   gts            --gts: the published poses (the fixture's gts.json) are the ground truth written
#   train          `dtf train detector` (tiny config) on the prepared REAL set
#   eval           `dtf eval pipeline` on the prepared REAL test split
set -u
step="$1" dtf="$2" tool="$3" assets="$4" work="$5"
fail() { echo "FAIL ($step): $*"; for f in "$work"/*.txt; do [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }; done; exit 1; }
frames=12
tree="$work/tree" broken="$work/tree-broken"
# Few SDF samples: the tests check the layout, not the samples.
prepare() { "$dtf" prepare nocs --sdf-volume-samples 2000 --sdf-surface-samples 500 "$@"; }
count() { find "$1" -maxdepth 1 -name "$2" | wc -l; }

case "$step" in
  setup)
    rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
    "$tool" "$tree" "$frames" || fail "fixture tree"
    cp -r "$tree" "$broken" || fail "copy"
    head -c 100 "$tree/real/train/scene_1/0002_mask.png" > "$broken/real/train/scene_1/0002_mask.png"
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' > "$broken/obj_models/real_train/mug_8000_train.obj"
    echo "setup-ok"
    ;;
  end_to_end)
    out="$work/out1"
    rm -rf "$out"
    prepare --root "$tree" --out "$out" --threads 2 > "$work/run1.txt" 2> "$work/run1-err.txt" || fail "exit status $?"
    for set in camera real; do
      for split in train test; do
        d="$out/$set/scenes/$split"
        [ "$(count "$d" '*_gt.json')" = "$frames" ] || fail "$d: $(count "$d" '*_gt.json') gt.json files, not $frames"
        [ "$(count "$d" '*_color.png')" = "$frames" ] || fail "$d: colour files"
        [ -s "$d/intrinsics.json" ] || fail "$d/intrinsics.json missing"
        [ "$(wc -l < "$d/sources.txt")" = "$frames" ] || fail "$d/sources.txt: not $frames lines"
        grep -q '"category"' "$d/000000_gt.json" || fail "$d/000000_gt.json has no object"
        [ "$(count "$out/$set/instances/$split" '*.sdf')" = 6 ] || fail "$out/$set/instances/$split: not 6 .sdf files"
      done
      [ "$(jq '.instances | length' "$out/$set/instances/index.json")" = 12 ] || fail "$set index.json: not 12 instances"
    done
    head -n 1 "$out/real/scenes/train/sources.txt" | grep -qx '000000 real/train/scene_1/0000' || fail "sources.txt first line"
    sed -n 11p "$out/camera/scenes/test/sources.txt" | grep -qx '000010 camera/val/00001/0000' || fail "sources.txt line 11"
    cmp -s "$out/real/scenes/train/000001_color.png" "$tree/real/train/scene_1/0001_color.png" || fail "colour not copied"
    grep -q '"fx": 577.5' "$out/camera/scenes/train/intrinsics.json" || fail "CAMERA intrinsics"
    grep -q '"fx": 591.0125' "$out/real/scenes/test/intrinsics.json" || fail "REAL intrinsics"
    # CAMERA's models have no metric size: it comes from the frames, within 2% of the demo truth.
    want=$(jq '.instances[] | select(.name == "bowl_8000") | .metric_scale' "$assets/demo/instances/index.json")
    got=$(jq '.instances[] | select(.name == "bowl_8000_train") | .metric_scale' "$out/camera/instances/index.json")
    awk -v w="$want" -v g="$got" 'BEGIN { d = (g - w) / w; exit !(d < 0.02 && d > -0.02) }' ||
      fail "bowl_8000_train metric scale $got, the demo's $want"
    grep -q "48 frames prepared, 0 frames already prepared, 0 frames skipped" "$work/run1.txt" || fail "summary"
    [ "$(jq '.totals.frames_prepared' "$out/prepare_report.json")" = 48 ] || fail "prepare_report.json"
    echo "end-to-end-ok"
    ;;
  resume)
    out="$work/out1"
    touch "$work/stamp" && sleep 1
    prepare --root "$tree" --out "$out" --threads 2 > "$work/run2.txt" 2> "$work/run2-err.txt" || fail "exit status $?"
    grep -q "0 frames prepared, 48 frames already prepared" "$work/run2.txt" || fail "does not say 48 frames already prepared"
    grep -q "0 models prepared, 24 models already prepared" "$work/run2.txt" || fail "does not say 24 models already prepared"
    # Fewer frames than the first run: still nothing rewritten, sources.txt still lists all.
    prepare --root "$tree" --out "$out" --threads 2 --max-frames 5 > "$work/run2b.txt" 2>> "$work/run2-err.txt" ||
      fail "exit status $? (--max-frames 5)"
    grep -q "0 frames prepared, 20 frames already prepared" "$work/run2b.txt" || fail "--max-frames 5: not 20 frames already prepared"
    newer=$(find "$out" -type f -newer "$work/stamp" ! -name prepare_report.json)
    [ -z "$newer" ] || fail "rewrote: $newer"
    echo "resume-ok"
    ;;
  threads)
    out="$work/out-threads1"
    rm -rf "$out"
    prepare --root "$tree" --out "$out" --threads 1 > "$work/run3.txt" 2> "$work/run3-err.txt" || fail "exit status $?"
    diff -r -x prepare_report.json "$work/out1" "$out" > "$work/diff.txt" || fail "--threads 1 and 2 differ: $(head -n 5 "$work/diff.txt")"
    echo "threads-ok"
    ;;
  broken_frame)
    out="$work/out-broken"
    rm -rf "$out"
    prepare --root "$broken" --out "$out" --splits real_train --threads 2 > "$work/run4.txt" 2> "$work/run4-err.txt" ||
      fail "exit status $? (a broken frame must not end the run)"
    grep -q "skipped real_train real/train/scene_1/0002: .*scene_1/0002_mask.png" "$work/run4-err.txt" || fail "the broken file is not named"
    grep -q "11 frames prepared, 0 frames already prepared, 1 frames skipped; 5 models prepared, 0 models already prepared, 1 models skipped" "$work/run4.txt" || fail "summary"
    grep -q "skipped real_train mug_8000_train: .*real_train/mug_8000_train.obj" "$work/run4-err.txt" || fail "the broken model is not named"
    [ ! -e "$out/real/scenes/train/000002_gt.json" ] || fail "the broken frame was written"
    [ "$(wc -l < "$out/real/scenes/train/sources.txt")" = 11 ] || fail "sources.txt lists the broken frame"
    jq -e 'any(.skipped[]; .reason | test("0002_mask.png"))' "$out/prepare_report.json" > /dev/null || fail "report"
    echo "broken-frame-ok"
    ;;
  gts)
    out="$work/out-gts"
    rm -rf "$out"
    prepare --root "$tree" --out "$out" --splits real_test --gts "$tree/gts.json" > "$work/run5.txt" 2> "$work/run5-err.txt" ||
      fail "exit status $?"
    # Frame 5 of the split is demo frame 1: its objects' R and t as published, to the last digits.
    pose='[.objects[] | select(.instance_id == 2) | (.R + .t)] | first'
    paste <(jq -c "$pose" "$out/real/scenes/test/000005_gt.json" | tr -d '[]' | tr ',' '\n') \
          <(jq -c "$pose" "$assets/demo/clean/0001_gt.json" | tr -d '[]' | tr ',' '\n') > "$work/gts-pairs.txt"
    [ "$(wc -l < "$work/gts-pairs.txt")" = 12 ] || fail "instance 2 of frame 000005 not found"
    awk '{ d = $1 - $2; if (d > 1e-9 || d < -1e-9) bad = 1 } END { exit bad }' "$work/gts-pairs.txt" ||
      fail "not the published pose: $(cat "$work/gts-pairs.txt")"
    echo "gts-ok"
    ;;
  train)
    rm -rf "$work/detector"
    "$dtf" train detector --data "$work/out1/real" --split train --config "$assets/detector/train_config_tiny.json" \
      --out "$work/detector" --threads 1 > "$work/train.txt" 2>&1 || fail "exit status $?"
    [ -s "$work/detector/detector.pt" ] || fail "no detector.pt"
    echo "train-ok"
    ;;
  eval)
    "$dtf" eval pipeline --data "$work/out1/real" --split test --no-chamfer --max-frames 2 --detector "$assets/detector" \
      --pose "$assets/pose" --field "$assets/field/model" --classifier "$assets/classifier" --out "$work/eval.json" \
      --threads 1 > "$work/eval.txt" 2>&1 || fail "exit status $?"
    [ -s "$work/eval.json" ] || fail "no eval.json"
    echo "eval-ok"
    ;;
  *) fail "unknown step" ;;
esac
