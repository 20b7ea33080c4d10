# Bad input through the real command line and viewer: each case must exit non-zero with
# a message naming the file or option, never 0, never a crash (a signal). tests/cli/expect_error.sh checks.
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
  set(DTF_BAD ${CMAKE_CURRENT_BINARY_DIR}/bad-input)
  set(DTF_ASSETS ${PROJECT_SOURCE_DIR}/assets)
  set(DTF_DEMO_FRAME ${PROJECT_SOURCE_DIR}/assets/demo/clean/0000)
  file(MAKE_DIRECTORY ${DTF_BAD})
  # dtf_help_defaults("COMMAND WORDS|REGEX" ...): `dtf COMMAND WORDS --help` shows REGEX (a default).
  function(dtf_help_defaults)
    foreach(help_case ${ARGN})
      string(REPLACE "|" ";" help_parts "${help_case}")
      list(GET help_parts 0 help_command)
      list(GET help_parts 1 help_regex)
      string(REPLACE " " "_" help_name "${help_command}")
      separate_arguments(help_args UNIX_COMMAND "${help_command}")
      add_test(NAME cli.help_defaults.${help_name} COMMAND $<TARGET_FILE:dtf> ${help_args} --help)
      set_tests_properties(cli.help_defaults.${help_name} PROPERTIES PASS_REGULAR_EXPRESSION "${help_regex}")
    endforeach()
  endfunction()
  # name | regex | command...
  macro(dtf_bad_input name regex)
    add_test(NAME cli.bad.${name} COMMAND ${DTF_EXPECT} "${regex}" ${ARGN})
    set_tests_properties(cli.bad.${name} PROPERTIES TIMEOUT 120 ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  endmacro()
  dtf_bad_input(missing_frame "nope/0000_color.png" $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_BAD}/nope/0000
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_input(absurd_threads "--threads must be" $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --threads 100000)
  dtf_bad_input(boxes_without_pose "need the pose stage" $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --boxes ${DTF_BAD}/b.png --threads 1)
  dtf_bad_input(category_check_unknown "--category-check" $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --category-check maybe --threads 1)
  dtf_bad_input(eval_refine_steps_zero "--refine-steps" $<TARGET_FILE:dtf> eval pipeline --data ${DTF_BAD}
                --refine 2 --refine-steps 0 --out ${DTF_BAD}/e.json --threads 1)
  dtf_bad_input(point_classifier_unknown "--point-classifier" $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --point-classifier sometimes --threads 1)
  dtf_bad_input(missing_classifier "nowhere/classifier_manifest.json" $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --pose ${DTF_ASSETS}/pose --field ${DTF_ASSETS}/field/model
                --classifier ${DTF_BAD}/nowhere --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_input(train_classifier_without_scenes "scenes/train" $<TARGET_FILE:dtf> train classifier --data ${DTF_BAD}/empty-set
                --config ${DTF_ASSETS}/classifier/tiny.json --out ${DTF_BAD}/cls --threads 1)
  dtf_bad_input(heading_check_unknown "--heading-check" $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --heading-check perhaps --threads 1)
  dtf_bad_input(eval_objects_is_a_file "needs a folder" $<TARGET_FILE:dtf> eval pipeline --data ${DTF_BAD}
                --objects ${PROJECT_SOURCE_DIR}/README.md --out ${DTF_BAD}/e.json --threads 1)
  dtf_bad_input(pose_subsets_zero "--pose-subsets" $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --pose-subsets 0 --threads 1)
  dtf_bad_input(eval_pose_subsets_huge "--pose-subsets" $<TARGET_FILE:dtf> eval pipeline --data ${DTF_BAD}
                --pose-subsets 1000 --out ${DTF_BAD}/e.json --threads 1)
  dtf_bad_input(eval_heading_check_unknown "--heading-check" $<TARGET_FILE:dtf> eval pipeline --data ${DTF_BAD}
                --heading-check perhaps --out ${DTF_BAD}/e.json --threads 1)
  dtf_bad_input(bench_category_check_unknown "--category-check" $<TARGET_FILE:dtf> bench --end-to-end-only
                --frames-dir ${PROJECT_SOURCE_DIR}/assets/demo --category-check sometimes --repeats 1 --threads 1)
  dtf_bad_input(synth_instance_seed_negative "--instance-seed" $<TARGET_FILE:dtf> synth --out ${DTF_BAD}/synth
                --split train --scenes 0 --instance-seed -5 --threads 1)
  dtf_bad_input(mesh_resolution_zero "--res" $<TARGET_FILE:dtf> field mesh --field ${DTF_ASSETS}/field/model
                --category mug --res 0 --out ${DTF_BAD}/m.glb --threads 1)
  dtf_bad_input(mesh_resolution_huge "--res" $<TARGET_FILE:dtf> field mesh --field ${DTF_ASSETS}/field/model
                --category mug --res 100000 --out ${DTF_BAD}/m.glb --threads 1)
  dtf_bad_input(mesh_unknown_extension "m.xyz" $<TARGET_FILE:dtf> field mesh --field ${DTF_ASSETS}/field/model
                --category mug --res 16 --out ${DTF_BAD}/m.xyz --threads 1)
  dtf_bad_input(missing_field_model "nowhere" $<TARGET_FILE:dtf> field mesh --field ${DTF_BAD}/nowhere
                --category mug --out ${DTF_BAD}/m.glb --threads 1)
  dtf_bad_input(eval_missing_split "scenes/test" $<TARGET_FILE:dtf> eval detector --data ${DTF_BAD}/empty-set
                --out ${DTF_BAD}/e.json --threads 1)
  dtf_bad_input(viewer_bad_frame "not-a-frame" $<TARGET_FILE:dtf-viewer> --headless --frames 1 --size 320x200
                --screenshot ${DTF_BAD}/v.png ${DTF_BAD}/not-a-frame)
  # Truncated weights: the field's torch file, the detector's, and the viewer's .dtfw.
  add_test(NAME cli.bad.setup_truncated_models COMMAND ${CMAKE_COMMAND} -E chdir ${DTF_BAD} bash -c
           "${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_model_copy.sh ${DTF_ASSETS}/field/model field-cut field.pt 5000 && ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_model_copy.sh ${DTF_ASSETS}/detector detector-cut detector.pt 3000")
  set_tests_properties(cli.bad.setup_truncated_models PROPERTIES FIXTURES_SETUP truncated_models)
  dtf_bad_input(truncated_field_weights "field-cut" $<TARGET_FILE:dtf> field mesh --field ${DTF_BAD}/field-cut
                --category mug --out ${DTF_BAD}/m.glb --threads 1)
  dtf_bad_input(truncated_detector_weights "detector-cut" $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_BAD}/detector-cut --out ${DTF_BAD}/r.json --threads 1)
  set_tests_properties(cli.bad.truncated_field_weights cli.bad.truncated_detector_weights PROPERTIES FIXTURES_REQUIRED truncated_models)

  # Inputs that used to give silent wrong answers (a frame missing from a data set, a cloud in the
  # wrong frame, a folder read as JSON, a viewer exiting 0 on a broken model).
  add_test(NAME cli.bad.setup_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_bad_inputs.sh ${DTF_ASSETS} ${DTF_BAD}/made)
  set_tests_properties(cli.bad.setup_inputs PROPERTIES FIXTURES_SETUP bad_inputs)
  dtf_bad_input(eval_frame_without_colour "0001_color.png: file not found" $<TARGET_FILE:dtf> eval detector --data ${DTF_BAD}/made/set-missing-colour
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/e.json --threads 1)
  dtf_bad_input(fit_points_not_canonical "far-points.obj: 40 of 40 points lie outside the canonical cube" $<TARGET_FILE:dtf> field fit
                --field ${DTF_ASSETS}/field/model --points ${DTF_BAD}/made/far-points.obj --category mug --out ${DTF_BAD}/c.json --threads 1)
  dtf_bad_input(fit_too_few_points "three-points.obj: has 3 point" $<TARGET_FILE:dtf> field fit
                --field ${DTF_ASSETS}/field/model --points ${DTF_BAD}/made/three-points.obj --category mug --out ${DTF_BAD}/c.json --threads 1)
  dtf_bad_input(viewer_truncated_dtfw "field.dtfw: truncated" $<TARGET_FILE:dtf-viewer> --headless --frames 1 --size 320x200
                --assets ${DTF_BAD}/made/assets-cut-dtfw --edit mug --screenshot ${DTF_BAD}/v.png ${DTF_DEMO_FRAME})
  set_tests_properties(cli.bad.eval_frame_without_colour cli.bad.fit_points_not_canonical cli.bad.fit_too_few_points
                       cli.bad.viewer_truncated_dtfw PROPERTIES FIXTURES_REQUIRED bad_inputs)
  # Legal but suspicious input: a headless viewer says on stderr what its status line says.
  add_test(NAME cli.viewer_warns_on_stderr COMMAND $<TARGET_FILE:dtf-viewer> --headless --frames 1 --size 320x200
           --screenshot ${DTF_BAD}/w.png ${DTF_BAD}/made/no-intrinsics/0000)
  set_tests_properties(cli.viewer_warns_on_stderr PROPERTIES FIXTURES_REQUIRED bad_inputs TIMEOUT 120
                       PASS_REGULAR_EXPRESSION "dtf-viewer: warning: .*no-intrinsics/0000: intrinsics are the REAL275 default")
  dtf_bad_input(viewer_missing_assets "nowhere/assets: --assets must be a folder" $<TARGET_FILE:dtf-viewer> --headless --frames 1
                --size 320x200 --screenshot ${DTF_BAD}/v.png --assets ${DTF_BAD}/nowhere/assets ${DTF_DEMO_FRAME})
  dtf_bad_input(detect_folder_as_frame "is a folder; a frame is named by its prefix" $<TARGET_FILE:dtf> detect --no-pose
                --frame ${PROJECT_SOURCE_DIR}/assets/demo/clean --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_input(detect_overlay_not_png "o.jpg: must be a .png" $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_DEMO_FRAME}
                --detector ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --overlay ${DTF_BAD}/o.jpg --threads 1)
  dtf_bad_input(metrics_pred_is_folder "is a folder, not a file" $<TARGET_FILE:dtf> metrics
                --gt ${PROJECT_SOURCE_DIR}/tests/data/metrics/gt.json --pred ${DTF_BAD} --out ${DTF_BAD}/m.json)
endif()
