# Tests that run the real programs (included by tests/CMakeLists.txt), and the render benchmark.

# The viewer's frame loop is a library; the app tests step it headless.
if(TARGET dtf_app_tests AND TARGET dtf_viewer)
  target_link_libraries(dtf_app_tests PRIVATE dtf_viewer)
endif()
# So do `dtf`'s commands: the tests parse their command lines (pipeline_settings_entry_points_test.cpp).
if(TARGET dtf_app_tests AND TARGET dtf_cli)
  target_link_libraries(dtf_app_tests PRIVATE dtf_cli)
endif()

if(TARGET dtf-viewer)
  # The real window path: GLFW needs an X display, so it runs inside a virtual one.
  find_program(DTF_XVFB_RUN xvfb-run)
  if(DTF_XVFB_RUN)
    add_test(NAME viewer.window_30_frames COMMAND ${DTF_XVFB_RUN} -a $<TARGET_FILE:dtf-viewer> --frames 30 --size 800x500)
    # Window mode saves recent files and the panel layout: into the build tree, not the user's
    # ~/.config (a layout saved at 800x500 there reopened the user's viewer with panels mid-screen).
    set_tests_properties(viewer.window_30_frames PROPERTIES TIMEOUT 120
                         ENVIRONMENT "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/viewer-window-config")
  endif()
  # Headless: writes a screenshot; a second test checks that the file is there and is a PNG.
  set(DTF_VIEWER_SHOT ${CMAKE_CURRENT_BINARY_DIR}/viewer-headless.png)
  add_test(NAME viewer.headless_screenshot
           COMMAND $<TARGET_FILE:dtf-viewer> --headless --frames 5 --size 640x400 --screenshot ${DTF_VIEWER_SHOT})
  set_tests_properties(viewer.headless_screenshot PROPERTIES TIMEOUT 120 FIXTURES_SETUP viewer_shot)
  add_test(NAME viewer.headless_screenshot_is_png
           COMMAND ${CMAKE_COMMAND} -DFILE=${DTF_VIEWER_SHOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/render/bench/check_png.cmake)
  set_tests_properties(viewer.headless_screenshot_is_png PROPERTIES FIXTURES_REQUIRED viewer_shot)
  add_test(NAME viewer.rejects_bad_size COMMAND $<TARGET_FILE:dtf-viewer> --headless --size 12by7)
  set_tests_properties(viewer.rejects_bad_size PROPERTIES WILL_FAIL TRUE)
endif()

# Not a test: `dtf_render_bench` times offscreen frames (run it by hand; timings are not asserted).
add_executable(dtf_render_bench ${CMAKE_CURRENT_SOURCE_DIR}/render/bench/render_bench.cpp)
target_link_libraries(dtf_render_bench PRIVATE dtf_render dtf_core)
target_include_directories(dtf_render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render)

# Root writes into read-only folders anyway, so the tests of that case skip themselves when the
# suite runs as root (as CI does): run them once more as the unprivileged user nobody, from a copy
# of the binary where the build folder is private (tests/cli/run_as_unprivileged.sh).
if(TARGET dtf_core_tests)
  add_test(NAME core.read_only_folders_unprivileged
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_as_unprivileged.sh $<TARGET_FILE:dtf_core_tests>
                   --gtest_filter=*ReadOnly*)
  set_tests_properties(core.read_only_folders_unprivileged PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "SKIPPED ]")
endif()

if(TARGET dtf)
  # `dtf bench` end to end with the point classifier and the category and heading checks on the
  # demo frames: the command runs and reports each one's stage (timings printed, never asserted).
  add_test(NAME cli.bench_end_to_end_with_checks
           COMMAND $<TARGET_FILE:dtf> bench --frames-dir ${PROJECT_SOURCE_DIR}/assets/demo/clean --end-to-end-only
                   --category-check on --heading-check on --repeats 1 --threads 1 --pose-subsets 2
                   --detector ${PROJECT_SOURCE_DIR}/assets/detector --pose ${PROJECT_SOURCE_DIR}/assets/pose
                   --field ${PROJECT_SOURCE_DIR}/assets/field/model --classifier ${PROJECT_SOURCE_DIR}/assets/classifier)
  set_tests_properties(cli.bench_end_to_end_with_checks PROPERTIES TIMEOUT 120
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1"
                       PASS_REGULAR_EXPRESSION "FPS at 640x480.*point classifier [0-9.]+ m?s/frame.*s/object [(]2 point subsets[)].*category check [0-9.]+ m?s/frame, heading check [0-9.]+ m?s/frame")
endif()

if(TARGET dtf)
  # `dtf train classifier` with the tiny config on the clean demo frames (seen as a data set's
  # train split), then `dtf detect` with the classifier it wrote: the command line end to end.
  set(DTF_CLS ${CMAKE_CURRENT_BINARY_DIR}/classifier-cli)
  add_test(NAME cli.train_classifier_then_detect
           COMMAND bash -c "set -e; rm -rf '${DTF_CLS}'; mkdir -p '${DTF_CLS}/set/scenes'; ln -s '${PROJECT_SOURCE_DIR}/assets/demo/clean' '${DTF_CLS}/set/scenes/train'
             '$<TARGET_FILE:dtf>' train classifier --data '${DTF_CLS}/set' --validation '${DTF_CLS}/set' --validation-split train --config '${PROJECT_SOURCE_DIR}/assets/classifier/tiny.json' --out '${DTF_CLS}/model' --steps 6 --threads 1
             test -s '${DTF_CLS}/model/classifier_manifest.json' && test -s '${DTF_CLS}/model/log.csv' && test -s '${DTF_CLS}/model/loss_curve.png'
             '$<TARGET_FILE:dtf>' detect --frame '${PROJECT_SOURCE_DIR}/assets/demo/clean/0000' --detector '${PROJECT_SOURCE_DIR}/assets/detector' --pose '${PROJECT_SOURCE_DIR}/assets/pose' --field '${PROJECT_SOURCE_DIR}/assets/field/model' --classifier '${DTF_CLS}/model' --out '${DTF_CLS}/r.json' --threads 1
             grep -q '\"category\"' '${DTF_CLS}/r.json' && grep -q '\"point_probabilities\"' '${DTF_CLS}/r.json' && grep -q '\"detector_score\"' '${DTF_CLS}/r.json'")
  set_tests_properties(cli.train_classifier_then_detect PROPERTIES TIMEOUT 180
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1"
                       PASS_REGULAR_EXPRESSION "validation: [0-9]+ clouds, accuracy")
endif()

if(TARGET dtf)
  # The decoding overrides of `dtf eval` and `dtf detect` (--weak-score-threshold,
  # --pose-subsets, --detector-mirror, --mug-heading) reach the run and its report, on the clean demo frames as a test split.
  set(DTF_OVR ${CMAKE_CURRENT_BINARY_DIR}/decoding-overrides)
  add_test(NAME cli.decoding_overrides_reach_the_reports
           COMMAND bash -c "set -e; rm -rf '${DTF_OVR}'; mkdir -p '${DTF_OVR}/set/scenes'; ln -s '${PROJECT_SOURCE_DIR}/assets/demo/clean' '${DTF_OVR}/set/scenes/test'
             '$<TARGET_FILE:dtf>' eval pipeline --data '${DTF_OVR}/set' --no-chamfer --max-frames 1 --weak-score-threshold 0 --pose-subsets 2 --detector-mirror on --mug-heading on --detector '${PROJECT_SOURCE_DIR}/assets/detector' --pose '${PROJECT_SOURCE_DIR}/assets/pose' --field '${PROJECT_SOURCE_DIR}/assets/field/model' --classifier '${PROJECT_SOURCE_DIR}/assets/classifier' --out '${DTF_OVR}/e.json' --threads 1
             grep -q '\"weak_score_threshold\": 0.0' '${DTF_OVR}/e.json' && grep -q '\"pose_subsets\": 2' '${DTF_OVR}/e.json' && grep -q '\"detector_mirror\": true' '${DTF_OVR}/e.json' && grep -q '\"mug_heading\": true' '${DTF_OVR}/e.json'
             '$<TARGET_FILE:dtf>' detect --frame '${PROJECT_SOURCE_DIR}/assets/demo/clean/0000' --detector '${PROJECT_SOURCE_DIR}/assets/detector' --pose '${PROJECT_SOURCE_DIR}/assets/pose' --field '${PROJECT_SOURCE_DIR}/assets/field/model' --classifier '${PROJECT_SOURCE_DIR}/assets/classifier' --weak-score-threshold 0.1 --pose-subsets 3 --out '${DTF_OVR}/r.json' --threads 1
             grep -q '\"pose_subsets\": 3' '${DTF_OVR}/r.json' && echo overrides-ok")
  set_tests_properties(cli.decoding_overrides_reach_the_reports PROPERTIES TIMEOUT 180
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "overrides-ok")
endif()

if(TARGET dtf)
  # `dtf train detector --init`: a tiny detector trained on the clean demo frames (twice: the same
  # losses, the config's seed makes the initial weights), then trained
  # further from its weights (training.json names them); the shipped detector's weights, which
  # do not fit the tiny config's network, are refused with the file named.
  set(DTF_FT ${CMAKE_CURRENT_BINARY_DIR}/detector-init)
  add_test(NAME cli.train_detector_from_weights
           COMMAND bash -c "set -e; rm -rf '${DTF_FT}'; mkdir -p '${DTF_FT}/set/scenes'; ln -s '${PROJECT_SOURCE_DIR}/assets/demo/clean' '${DTF_FT}/set/scenes/train'
             '$<TARGET_FILE:dtf>' train detector --data '${DTF_FT}/set' --config '${PROJECT_SOURCE_DIR}/assets/detector/train_config_tiny.json' --out '${DTF_FT}/first' --threads 1
             '$<TARGET_FILE:dtf>' train detector --data '${DTF_FT}/set' --config '${PROJECT_SOURCE_DIR}/assets/detector/train_config_tiny.json' --init '${DTF_FT}/first' --out '${DTF_FT}/second' --threads 1 > '${DTF_FT}/second.txt'
             grep -q 'starting from the weights of' '${DTF_FT}/second.txt'
             '$<TARGET_FILE:dtf>' train detector --data '${DTF_FT}/set' --config '${PROJECT_SOURCE_DIR}/assets/detector/train_config_tiny.json' --out '${DTF_FT}/again' --threads 1 > /dev/null
             diff <(sed 's/,[^,]*$//' '${DTF_FT}/first/training_log.csv') <(sed 's/,[^,]*$//' '${DTF_FT}/again/training_log.csv')
             grep -q '\"init\": \".*first\"' '${DTF_FT}/second/training.json'
             if '$<TARGET_FILE:dtf>' train detector --data '${DTF_FT}/set' --config '${PROJECT_SOURCE_DIR}/assets/detector/train_config_tiny.json' --init '${PROJECT_SOURCE_DIR}/assets/detector' --out '${DTF_FT}/third' --threads 1 2> '${DTF_FT}/err.txt'; then exit 1; fi
             grep -q 'detector/detector.pt' '${DTF_FT}/err.txt' && echo init-ok")
  set_tests_properties(cli.train_detector_from_weights PROPERTIES TIMEOUT 180
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "init-ok")
endif()
