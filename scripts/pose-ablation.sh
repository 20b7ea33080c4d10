#!/usr/bin/env bash
# The ablation of the paper's Table 3 on our data, in one command: trains the pose regression
# with each strategy switched off (assets/pose/ablation/*.json) next to the full config, all for
# the same number of steps, then evaluates each twice on the test split:
#   - with ground-truth masks (the detector's misses do not hide the pose step's differences),
#     where an unseen instance's code v is zero, the category's template;
#   - with the detector's masks and codes (the whole method, point classifier included), where
#     v is the detector's estimate for the instance, as the codes are meant to be used.
# The full model is also evaluated with IR refinement (ground-truth masks).
#
#   scripts/pose-ablation.sh DATA OUT [STEPS] [FRAMES]
#
# DATA: a `dtf synth` set with scenes/train and scenes/test; OUT: a folder for the models and
# reports; STEPS (default 500) per model; FRAMES (default 40) test frames. Prints the tables and
# writes OUT/ABLATION.md. Uses the shipped field (assets/field/model), detector and point
# classifier, and the `dtf` of build/ (DTF_BIN to override). A model already trained in OUT (its
# pose_manifest.json exists) is evaluated again, not retrained.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="$1"; out="$2"; steps="${3:-500}"; frames="${4:-40}"
dtf="${DTF_BIN:-$root/build/app/dtf}"
field="$root/assets/field/model"
mkdir -p "$out"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1

variants=("full:$root/assets/pose/paper.json")
for cfg in "$root"/assets/pose/ablation/*.json; do variants+=("$(basename "$cfg" .json):$cfg"); done

run_variant() {  # name config
  local name="$1" cfg="$2"
  if [ ! -f "$out/$name/pose_manifest.json" ]; then
    "$dtf" train pose --data "$data" --config "$cfg" --field "$field" --out "$out/$name" --steps "$steps" --threads 1 \
      > "$out/$name.train.log" 2>&1
  fi
  "$dtf" eval pipeline --data "$data" --split test --masks gt --no-chamfer --max-frames "$frames" \
    --pose "$out/$name" --field "$field" --out "$out/$name.eval.json" --threads 1 > "$out/$name.eval.log" 2>&1
  "$dtf" eval pipeline --data "$data" --split test --masks detector --no-chamfer --max-frames "$frames" \
    --detector "$root/assets/detector" --classifier "$root/assets/classifier" \
    --pose "$out/$name" --field "$field" --out "$out/$name.det.json" --threads 1 > "$out/$name.det.log" 2>&1
}

# Two at a time (one torch thread each): the machine this was made on has two cores.
jobs=0
for v in "${variants[@]}"; do
  run_variant "${v%%:*}" "${v#*:}" &
  jobs=$((jobs + 1))
  if [ "$jobs" -ge 2 ]; then wait -n; jobs=$((jobs - 1)); fi
done
wait
# Refinement on the full model.
"$dtf" eval pipeline --data "$data" --split test --masks gt --no-chamfer --max-frames "$frames" --refine 2 \
  --pose "$out/full" --field "$field" --out "$out/full_refine2.eval.json" --threads 2 > "$out/full_refine2.eval.log" 2>&1

# The mean row of the exact-IoU table of each report (suffix: .eval for ground-truth masks,
# .det for the detector's).
table() {  # suffix title
  echo "$2"
  echo
  echo "| variant | IoU25 | IoU50 | IoU75 | 5°2cm | 5°5cm | 10°2cm | 10°5cm | 10°10cm |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for log in "$out"/full"$1".log "$out"/full_refine2"$1".log "$out"/no_*"$1".log "$out"/paper_*"$1".log; do
    [ -f "$log" ] || continue
    name="$(basename "$log" "$1".log)"
    row="$(grep -m1 '^mean' "$log" | awk '{$1=""; print $0}' | sed 's/^ //; s/ *[^ ]*$//; s/ \+/ | /g')"
    echo "| $name | $row |"
  done
  echo
}
{
  table .eval "Ground-truth masks (v = 0 for unseen instances):"
  table .det "Detector masks and codes (the whole method):"
  echo "steps per model: $steps, test frames: $frames"
} | tee "$out/ABLATION.md"
