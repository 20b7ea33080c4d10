# A user's own RGB-D capture (colour + depth + camera, no annotations) through the real programs:
# `dtf detect` gives the same objects whichever way the frame is named (prefix, --color/--depth
# with --intrinsics, files of the user's own names) and as on the annotated demo frame it was
# copied from; the viewer opens it and runs Detect headless; `dtf eval pipeline --objects DIR` on a
# split without ground truth writes its predictions only; bad camera flags and `dtf eval` without
# --objects on such a split stop with errors naming the flag or the folder.
# Fixtures come from tests/cli/make_capture.sh.
if(TARGET dtf AND TARGET dtf-viewer AND DEFINED DTF_EXPECT)
  set(DTF_CAPTURE ${CMAKE_CURRENT_BINARY_DIR}/capture)
  set(DTF_CAPTURE_K 577.5,577.5,319.5,239.5)  # the demo's intrinsics.json
  add_test(NAME cli.capture.setup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_capture.sh ${DTF_ASSETS} ${DTF_CAPTURE})
  set_tests_properties(cli.capture.setup PROPERTIES FIXTURES_SETUP capture)
  macro(dtf_capture_test name)
    add_test(NAME cli.capture.${name} COMMAND ${ARGN})
    set_tests_properties(cli.capture.${name} PROPERTIES FIXTURES_REQUIRED capture TIMEOUT 120
                         ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  endmacro()
  dtf_capture_test(detect_prefix $<TARGET_FILE:dtf> detect --frame ${DTF_CAPTURE}/bare/0000 --out ${DTF_CAPTURE}/r_prefix/r.json
                   --threads 1)
  dtf_capture_test(detect_files $<TARGET_FILE:dtf> detect --color ${DTF_CAPTURE}/bare/0000_color.png
                   --depth ${DTF_CAPTURE}/bare/0000_depth.png --intrinsics ${DTF_CAPTURE_K} --out ${DTF_CAPTURE}/r_files/r.json
                   --threads 1)
  dtf_capture_test(detect_own_names $<TARGET_FILE:dtf> detect --color ${DTF_CAPTURE}/mine/rgb.png
                   --depth ${DTF_CAPTURE}/mine/depth.png --intrinsics ${DTF_CAPTURE_K} --depth-scale 1000
                   --out ${DTF_CAPTURE}/r_mine/r.json --threads 1)
  dtf_capture_test(detect_annotated $<TARGET_FILE:dtf> detect --frame ${DTF_ASSETS}/demo/clean/0000
                   --out ${DTF_CAPTURE}/r_full/r.json --threads 1)
  foreach(form prefix files own_names annotated)
    set_tests_properties(cli.capture.detect_${form} PROPERTIES FIXTURES_SETUP capture_detect)
  endforeach()
  dtf_capture_test(same_objects ${CMAKE_CURRENT_SOURCE_DIR}/cli/same_detect_objects.sh ${DTF_CAPTURE}/r_full/r.json
                   ${DTF_CAPTURE}/r_prefix/r.json ${DTF_CAPTURE}/r_files/r.json ${DTF_CAPTURE}/r_mine/r.json)
  set_tests_properties(cli.capture.same_objects PROPERTIES FIXTURES_REQUIRED "capture;capture_detect")
  # The viewer on the bare capture: it opens (no "0000_mask.png: file not found"), Detect runs,
  # the screenshot is written.
  dtf_capture_test(viewer_detect_prefix bash -c "rm -f \"$2\" && \"$0\" --headless --size 640x400 --detect --screenshot \"$2\" \"$1\" && test -s \"$2\""
                   $<TARGET_FILE:dtf-viewer> ${DTF_CAPTURE}/bare/0000 ${DTF_CAPTURE}/viewer_prefix.png)
  dtf_capture_test(viewer_detect_files bash -c "rm -f \"$3\" && \"$0\" --headless --size 640x400 --detect --screenshot \"$3\" --color \"$1\" --depth \"$2\" --intrinsics ${DTF_CAPTURE_K} && test -s \"$3\""
                   $<TARGET_FILE:dtf-viewer> ${DTF_CAPTURE}/mine/rgb.png ${DTF_CAPTURE}/mine/depth.png ${DTF_CAPTURE}/viewer_files.png)
  # Edit and Interpolation on a detected object of the bare capture.
  dtf_capture_test(viewer_edit bash -c "rm -f \"$2\" && \"$0\" --headless --size 640x400 --detect --edit object:0 --screenshot \"$2\" \"$1\" && test -s \"$2\""
                   $<TARGET_FILE:dtf-viewer> ${DTF_CAPTURE}/bare/0000 ${DTF_CAPTURE}/viewer_edit.png)
  dtf_capture_test(viewer_interp bash -c "rm -f \"$2\" && \"$0\" --headless --size 640x400 --detect --interp object:0,mug,0.5 --screenshot \"$2\" \"$1\" && test -s \"$2\""
                   $<TARGET_FILE:dtf-viewer> ${DTF_CAPTURE}/bare/0000 ${DTF_CAPTURE}/viewer_interp.png)
  # Bad camera flags and incomplete file pairs name the flag.
  macro(dtf_capture_error name regex)
    dtf_bad_input(capture_${name} "${regex}" ${ARGN})
    set_tests_properties(cli.bad.capture_${name} PROPERTIES FIXTURES_REQUIRED capture)
  endmacro()
  dtf_capture_error(intrinsics_three_values "--intrinsics: expected fx,fy,cx,cy" $<TARGET_FILE:dtf> detect --no-pose
                    --frame ${DTF_CAPTURE}/bare/0000 --intrinsics 600,600,320 --out ${DTF_CAPTURE}/r.json --threads 1)
  dtf_capture_error(intrinsics_zero_focal "--intrinsics: fx and fy must be positive" $<TARGET_FILE:dtf> detect --no-pose
                    --frame ${DTF_CAPTURE}/bare/0000 --intrinsics 0,600,320,240 --out ${DTF_CAPTURE}/r.json --threads 1)
  dtf_capture_error(depth_scale_zero "--depth-scale: must be a positive number" $<TARGET_FILE:dtf> detect --no-pose
                    --frame ${DTF_CAPTURE}/bare/0000 --depth-scale 0 --out ${DTF_CAPTURE}/r.json --threads 1)
  dtf_capture_error(color_without_depth "--color .*rgb.png needs --depth" $<TARGET_FILE:dtf> detect --no-pose
                    --color ${DTF_CAPTURE}/mine/rgb.png --out ${DTF_CAPTURE}/r.json --threads 1)
  dtf_capture_error(frame_and_files "not both" $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_CAPTURE}/bare/0000
                    --color ${DTF_CAPTURE}/mine/rgb.png --depth ${DTF_CAPTURE}/mine/depth.png --out ${DTF_CAPTURE}/r.json)
  dtf_capture_error(viewer_bad_intrinsics "--intrinsics: expected fx,fy,cx,cy" $<TARGET_FILE:dtf-viewer> --headless
                    --frames 1 --size 320x200 --screenshot ${DTF_CAPTURE}/bad.png --intrinsics 1,2 ${DTF_CAPTURE}/bare/0000)
  dtf_capture_error(bench_bad_depth_scale "--depth-scale: must be a positive number" $<TARGET_FILE:dtf> bench
                    --frames-dir ${DTF_CAPTURE}/bare --depth-scale -5 --repeats 1 --end-to-end-only --threads 1)
  # `dtf eval` on frames without ground truth: a clear error naming the folder, not a crash or a
  # table of zeros.
  dtf_capture_error(eval_pipeline_no_ground_truth "eval/scenes/test: has no ground truth to score" $<TARGET_FILE:dtf> eval
                    pipeline --data ${DTF_CAPTURE}/eval --out ${DTF_CAPTURE}/e.json --threads 1)
  dtf_capture_error(eval_detector_no_ground_truth "eval/scenes/test: has no ground truth to score" $<TARGET_FILE:dtf> eval
                    detector --data ${DTF_CAPTURE}/eval --out ${DTF_CAPTURE}/e.json --threads 1)
  # With --objects the same split runs for its predictions: pred.json written, no gt.json, the
  # report says it scored nothing.
  dtf_capture_test(eval_pipeline_predictions_only bash -c "rm -rf \"$2\" && mkdir -p \"$2\" && \"$0\" eval pipeline --data \"$1\" --out \"$2/e.json\" --objects \"$2/objects\" --no-chamfer --threads 1 | grep -q 'no ground truth in .*predictions only' && test -s \"$2/objects/pred.json\" && test ! -e \"$2/objects/gt.json\" && grep -q '\"scored\": false' \"$2/e.json\""
                   $<TARGET_FILE:dtf> ${DTF_CAPTURE}/eval ${DTF_CAPTURE}/eval_unscored)
  dtf_capture_error(eval_pipeline_no_gt_json "eval-no-gt/scenes/test: has no ground truth.*NNNN_gt.json" $<TARGET_FILE:dtf>
                    eval pipeline --data ${DTF_CAPTURE}/eval-no-gt --out ${DTF_CAPTURE}/e.json --threads 1)
endif()
