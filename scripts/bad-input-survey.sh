#!/usr/bin/env bash
# `bash scripts/bad-input-survey.sh [WORKDIR]`: feeds the built `dtf` and `dtf-viewer` the bad
# inputs it must refuse, made from the bundled demo frame, and prints one Markdown row per case:
# what was given, the exit status, and the first error or warning line. It is a report, not a test: the assertions live in ctest
# (tests/cli.cmake, tests/core/io_*, tests/app/*). An exit status of 128 or more (a signal) is
# marked CRASH. Needs ImageMagick and jq (installed with apt-get when missing) and a build in
# build/ (scripts/build.sh).
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DTF_BUILD_DIR:-$root/build}"
work="${1:-/tmp/dtf-bad-input-survey}"
dtf="$build/app/dtf"
viewer="$build/app/dtf-viewer"
[ -x "$dtf" ] || { echo "no $dtf: build first (scripts/build.sh)" >&2; exit 2; }
# ImageMagick's own convert (a machine may put a stand-in of that name earlier on PATH).
if ! /usr/bin/convert -version 2>/dev/null | grep -q ImageMagick || ! command -v jq >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq imagemagick jq >/dev/null ||
    { echo "needs imagemagick and jq" >&2; exit 2; }
fi
convert() { /usr/bin/convert "$@"; }
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
assets="$root/assets"
demo="$assets/demo/clean"
rm -rf "$work" && mkdir -p "$work"
cd "$work" || exit 2

# A fresh copy of demo frame 0000 (and the folder's intrinsics) in folder $1.
frame_copy() {
  mkdir -p "$1"
  cp "$demo"/0000_* "$demo/intrinsics.json" "$1/"
}
# Each case: `case NAME EXPECT DESCRIPTION -- COMMAND...`; EXPECT is "error" or "ok" (the input
# is legal and the command must succeed, maybe with a warning).
printf '| # | input | expected | exit | what the tool says |\n|---|---|---|---|---|\n'
n=0
crashes=0
wrong=0
case_run() {
  local name="$1" expect="$2" what="$3"
  shift 4
  n=$((n + 1))
  "$@" >"$work/$name.out" 2>"$work/$name.err" </dev/null
  local rc=$?
  local said
  # The tool's own line first (libpng and OpenMesh print chatter of their own before it).
  said="$(grep -m1 -E '^(dtf: error|dtf-viewer: [^w])' "$work/$name.err" | cut -c1-220)"
  [ -z "$said" ] && said="$(grep -m1 -E '^(dtf-viewer: warning|warning|note)' "$work/$name.err" | cut -c1-220)"
  [ -z "$said" ] && said="$(grep -m1 -E 'error|warning' "$work/$name.err" | cut -c1-220)"
  said="${said//|/\\|}"
  said="${said//$work\//}"
  local verdict="$rc"
  if [ "$rc" -ge 128 ]; then verdict="CRASH ($rc)"; crashes=$((crashes + 1)); fi
  if { [ "$expect" = error ] && [ "$rc" -eq 0 ]; } || { [ "$expect" = ok ] && [ "$rc" -ne 0 ]; }; then
    verdict="$verdict (unexpected)"; wrong=$((wrong + 1))
  fi
  printf '| %d | %s | %s | %s | %s |\n' "$n" "$what" "$expect" "$verdict" "${said:-(nothing)}"
}
detect() { "$dtf" detect --no-pose --threads 1 --detector "$assets/detector" --frame "$1/0000" --out "$work/r.json"; }
detect_pose() { "$dtf" detect --threads 1 --detector "$assets/detector" --pose "$assets/pose" --field "$assets/field/model" --frame "$1/0000" --out "$work/r.json"; }
view() { "$viewer" --headless --frames 1 --size 320x200 --screenshot "$work/v.png" "$@"; }

# --- image files ---------------------------------------------------------------------------
frame_copy f-missing && rm f-missing/0000_color.png
case_run colour_missing error "colour image missing" -- detect f-missing
frame_copy f-empty && : >f-empty/0000_color.png
case_run colour_empty error "colour image empty (0 bytes)" -- detect f-empty
frame_copy f-trunc && head -c 2000 "$demo/0000_color.png" >f-trunc/0000_color.png
case_run colour_truncated error "colour image truncated (first 2000 bytes)" -- detect f-trunc
frame_copy f-text && echo "not an image" >f-text/0000_color.png
case_run colour_text error "colour file is text" -- detect f-text
frame_copy f-dtrunc && head -c 3000 "$demo/0000_depth.png" >f-dtrunc/0000_depth.png
case_run depth_truncated error "depth image truncated" -- detect f-dtrunc
frame_copy f-d8 && convert "$demo/0000_depth.png" -colorspace gray -depth 8 -define png:color-type=0 -define png:bit-depth=8 PNG:f-d8/0000_depth.png
case_run depth_8bit error "depth 8-bit single channel" -- detect f-d8
frame_copy f-c16 && convert "$demo/0000_color.png" -depth 16 PNG48:f-c16/0000_color.png
case_run colour_16bit error "colour 16-bit" -- detect f-c16
frame_copy f-grey && convert "$demo/0000_color.png" -colorspace gray -depth 8 PNG8:f-grey/0000_color.png
case_run colour_grey ok "colour greyscale 8-bit" -- detect f-grey
frame_copy f-dsize && convert "$demo/0000_depth.png" -resize 320x240! f-dsize/0000_depth.png
case_run depth_other_size error "depth 320x240, colour 640x480" -- detect f-dsize
frame_copy f-msize && convert "$demo/0000_mask.png" -filter point -resize 320x240! f-msize/0000_mask.png
case_run mask_other_size error "mask 320x240, colour 640x480 (viewer, which reads the annotations)" -- view f-msize/0000
frame_copy f-mid && sed -i '/^1 /d' f-mid/0000_meta.txt
case_run mask_id_not_in_meta error "mask id 1 missing from meta.txt (viewer, which reads the annotations)" -- view f-mid/0000
frame_copy f-metaid && echo "9 1 bottle_9999" >>f-metaid/0000_meta.txt
case_run meta_id_not_in_mask ok "meta.txt id 9 absent from the mask, legal in REAL275 (occluded) (viewer, which reads the annotations)" -- view f-metaid/0000
frame_copy f-float && convert "$demo/0000_depth.png" -define quantum:format=floating-point -depth 32 TIFF:f-float/0000_depth.png
case_run depth_float error "depth as 32-bit float (TIFF bytes under the .png name)" -- detect f-float

case_run viewer_colour_truncated error "viewer: colour image truncated" -- view f-trunc/0000
case_run viewer_depth_8bit error "viewer: depth 8-bit single channel" -- view f-d8/0000
case_run viewer_depth_other_size error "viewer: depth 320x240, colour 640x480" -- view f-dsize/0000

# --- depth values ---------------------------------------------------------------------------
frame_copy f-zero && convert "$demo/0000_depth.png" -evaluate set 0 -colorspace gray -define png:color-type=0 -define png:bit-depth=16 PNG:f-zero/0000_depth.png
case_run depth_all_zero error "depth all zeros" -- detect f-zero
frame_copy f-sat && convert "$demo/0000_depth.png" -evaluate set 65535 -colorspace gray -define png:color-type=0 -define png:bit-depth=16 PNG:f-sat/0000_depth.png
case_run depth_all_65535 error "depth all 65535 (saturated, read as holes)" -- detect f-sat
frame_copy f-huge && convert "$demo/0000_depth.png" -evaluate set 60000 -colorspace gray -define png:color-type=0 -define png:bit-depth=16 PNG:f-huge/0000_depth.png
case_run depth_all_60m ok "depth all 60 m (legal, far)" -- detect f-huge
frame_copy f-hole
# Depth zeroed wherever the mask holds an object (mask background is 255): every object has a
# mask but no valid point inside it.
convert "$demo/0000_depth.png" \( "$demo/0000_mask.png" -threshold 99.9% \) -compose multiply -composite \
  -colorspace gray -define png:color-type=0 -define png:bit-depth=16 PNG:f-hole/0000_depth.png
case_run mask_without_depth ok "no valid depth inside any mask (pose stage on)" -- detect_pose f-hole

# --- intrinsics -------------------------------------------------------------------------------
frame_copy f-noint && rm f-noint/intrinsics.json
case_run intrinsics_missing ok "no intrinsics.json (NOCS default camera assumed)" -- detect f-noint
frame_copy f-fx0 && jq '.fx = 0' "$demo/intrinsics.json" >f-fx0/intrinsics.json
case_run viewer_intrinsics_missing ok "viewer: no intrinsics.json" -- view f-noint/0000
case_run intrinsics_fx_zero error "fx = 0" -- detect f-fx0
frame_copy f-fyneg && jq '.fy = -577.5' "$demo/intrinsics.json" >f-fyneg/intrinsics.json
case_run intrinsics_fy_negative error "fy negative" -- detect f-fyneg
frame_copy f-cx && jq '.cx = 900' "$demo/intrinsics.json" >f-cx/intrinsics.json
case_run intrinsics_cx_outside error "principal point outside the image (cx = 900)" -- detect f-cx
frame_copy f-intsize && jq '.width = 320' "$demo/intrinsics.json" >f-intsize/intrinsics.json
case_run intrinsics_size error "intrinsics for 320 wide, images 640 wide" -- detect f-intsize
frame_copy f-intjson && echo '{"fx": 577.5,' >f-intjson/intrinsics.json
case_run intrinsics_malformed error "intrinsics.json malformed" -- detect f-intjson

# --- meta.txt and ground truth ----------------------------------------------------------------
frame_copy f-metaline && echo "seven bowl" >>f-metaline/0000_meta.txt
case_run meta_malformed error "meta.txt line that is not 'id class model' (viewer, which reads the annotations)" -- view f-metaline/0000
frame_copy f-metacls && sed -i 's/^1 2 /1 17 /' f-metacls/0000_meta.txt
case_run meta_unknown_class error "meta.txt class id 17 (viewer, which reads the annotations)" -- view f-metacls/0000
frame_copy f-gtR && jq '.objects[0].R[0] = 5.0' "$demo/0000_gt.json" >f-gtR/0000_gt.json
mkdir -p f-gtR-set/scenes/test && cp f-gtR/* f-gtR-set/scenes/test/
case_run gt_not_rotation_eval error "gt.json R not a rotation (through dtf eval)" -- "$dtf" eval detector --data f-gtR-set --detector "$assets/detector" --out e.json --threads 1
frame_copy f-gtcat && jq '.objects[0].category = "teapot"' "$demo/0000_gt.json" >f-gtcat/0000_gt.json
case_run gt_unknown_category error "gt.json category teapot (through the viewer)" -- view f-gtcat/0000
frame_copy f-gtsize && jq '.objects[0].size[1] = -0.1' "$demo/0000_gt.json" >f-gtsize/0000_gt.json
case_run gt_negative_size error "gt.json negative size (through the viewer)" -- view f-gtsize/0000
gt="$root/tests/data/metrics/gt.json" pred="$root/tests/data/metrics/pred.json"
case_run metrics_good ok "dtf metrics on the fixture pair" -- "$dtf" metrics --gt "$gt" --pred "$pred"
jq '.frames[0].objects[1].R[0] = 2' "$pred" >pred-R.json
case_run metrics_not_rotation error "results JSON: frame 0000 object 1 R not a rotation" -- "$dtf" metrics --gt "$gt" --pred pred-R.json
jq '.frames[0].objects[0].size[2] = -1' "$pred" >pred-size.json
case_run metrics_negative_size error "results JSON: negative size" -- "$dtf" metrics --gt "$gt" --pred pred-size.json
jq '.frames[0].objects[0].category = "teapot"' "$pred" >pred-cat.json
case_run metrics_unknown_category error "results JSON: category teapot" -- "$dtf" metrics --gt "$gt" --pred pred-cat.json
head -c 300 "$pred" >pred-cut.json
case_run metrics_truncated error "results JSON truncated" -- "$dtf" metrics --gt "$gt" --pred pred-cut.json
jq 'del(.frames[0].objects[0].score)' "$pred" >pred-noscore.json
case_run metrics_no_score error "results JSON without a score" -- "$dtf" metrics --gt "$gt" --pred pred-noscore.json
jq '.frames[0].objects[0].t[0] = "x"' "$pred" >pred-tstr.json
case_run metrics_t_string error "results JSON: t holds a string" -- "$dtf" metrics --gt "$gt" --pred pred-tstr.json

# --- model files ------------------------------------------------------------------------------
case_run detector_missing error "detector folder missing" -- "$dtf" detect --no-pose --threads 1 --detector nowhere --frame "$demo/0000" --out r.json
mkdir -p det-cut && cp "$assets"/detector/*.json det-cut/ && head -c 3000 "$assets/detector/detector.pt" >det-cut/detector.pt
case_run detector_truncated error "detector.pt truncated" -- "$dtf" detect --no-pose --threads 1 --detector det-cut --frame "$demo/0000" --out r.json
case_run detector_is_pose error "pose model given as the detector (other network)" -- "$dtf" detect --no-pose --threads 1 --detector "$assets/pose" --frame "$demo/0000" --out r.json
mkdir -p det-cfg && cp "$assets"/detector/* det-cfg/
jq '.baseWidth = 8' "$assets/detector/detector_config.json" >det-cfg/detector_config.json
case_run detector_other_config error "detector config says baseWidth 8 (weights of another config)" -- "$dtf" detect --no-pose --threads 1 --detector det-cfg --frame "$demo/0000" --out r.json
mkdir -p field-cut && cp "$assets"/field/model/*.json field-cut/ && head -c 5000 "$assets/field/model/field.pt" >field-cut/field.pt
case_run field_truncated error "field.pt truncated" -- "$dtf" field mesh --field field-cut --category mug --out m.glb --threads 1
case_run field_is_detector error "detector folder given as the field" -- "$dtf" field mesh --field "$assets/detector" --category mug --out m.glb --threads 1
mkdir -p pose-cut && cp "$assets"/pose/*.json pose-cut/ && head -c 4000 "$assets/pose/pose.pt" >pose-cut/pose.pt
case_run pose_truncated error "pose.pt truncated" -- "$dtf" detect --threads 1 --detector "$assets/detector" --pose pose-cut --field "$assets/field/model" --frame "$demo/0000" --out r.json
mkdir -p assets-dtfw && cp -r "$assets/detector" "$assets/pose" "$assets/field" assets-dtfw/ && head -c 5000 "$assets/field/field.dtfw" >assets-dtfw/field/field.dtfw
case_run viewer_dtfw_truncated error "viewer: field.dtfw truncated" -- view --assets assets-dtfw --edit mug "$demo/0000"
for i in $(seq 1 40); do echo "v $((1000 + i)) 1000 1000"; done >far-points.obj
case_run fit_far_points error "field fit: cloud outside the canonical cube" -- "$dtf" field fit --field "$assets/field/model" --points far-points.obj --category mug --out c.json --threads 1
printf 'v 0 0 0\nv 0.1 0 0\nv 0 0.1 0\n' >three-points.obj
case_run fit_three_points error "field fit: three points" -- "$dtf" field fit --field "$assets/field/model" --points three-points.obj --category mug --out c.json --threads 1
printf 'ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 nan\n0 0 0\n' >nan.ply
case_run fit_nan_ply error "field fit: ASCII PLY with nan" -- "$dtf" field fit --field "$assets/field/model" --points nan.ply --category mug --out c.json --threads 1

# --- paths and outputs -----------------------------------------------------------------------
frame_copy "sp ace/ünïcødé frame"
case_run path_spaces_unicode ok "frame under a folder with spaces and non-ASCII" -- detect "sp ace/ünïcødé frame"
case_run path_missing_unicode error "missing frame under a non-ASCII folder" -- detect "sp ace/nïcht-da"
mkdir -p ro && chmod 555 ro && chown nobody ro 2>/dev/null
if command -v runuser >/dev/null && [ "$(id -u)" -eq 0 ]; then
  chmod 755 "$work" && chmod o+rx "$build" "$build/app" 2>/dev/null
  case_run out_read_only error "--out in a read-only folder (as user nobody)" -- runuser -u nobody -- "$dtf" metrics --gt "$gt" --pred "$pred" --out "$work/ro/m.json"
else
  case_run out_read_only error "--out in a read-only folder" -- "$dtf" metrics --gt "$gt" --pred "$pred" --out ro/m.json
fi
case_run out_is_folder error "--out names a folder" -- "$dtf" metrics --gt "$gt" --pred "$pred" --out ro
case_run out_folder_missing error "--out in a folder that does not exist" -- "$dtf" field mesh --field "$assets/field/model" --category mug --res 16 --out no/such/m.glb --threads 1
case_run export_bad_ext error "--out with an unknown extension (.xyz)" -- "$dtf" field mesh --field "$assets/field/model" --category mug --res 16 --out m.xyz --threads 1
case_run frame_is_folder error "--frame names a folder" -- "$dtf" detect --no-pose --threads 1 --detector "$assets/detector" --frame "$demo" --out r.json
case_run viewer_not_a_frame error "viewer: a path that is no frame" -- view "$work/nothing-here"

echo
echo "$n cases, $crashes crashes, $wrong with an unexpected exit status."
[ "$crashes" -eq 0 ] && [ "$wrong" -eq 0 ]
