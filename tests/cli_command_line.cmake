# The command line's conventions, through the real programs: the shipped models found from any
# working folder and from an installed tree, one name per flag (an old name fails naming the new
# one), options a run does not read refused, output folders checked before the work, a frame named
# by one of its files, help for a bare command, defaults in --help.
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_ELSEWHERE ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_elsewhere.sh)
  set(DTF_ONE_THREAD "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

  # No model flags, a working folder outside the trees: the models beside the program are used,
  # and the timing line names the parts of the run.
  add_test(NAME cli.detect_from_another_folder
           COMMAND ${DTF_ELSEWHERE} $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME} --out r.json --threads 1)
  set_tests_properties(cli.detect_from_another_folder PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_ONE_THREAD}"
                       PASS_REGULAR_EXPRESSION "object\\(s\\) in .*in all: loading models [^,]+, reading the frame [^,]+, detector [^,]+, pose stage .*, writing")
  add_test(NAME cli.bench_from_another_folder
           COMMAND ${DTF_ELSEWHERE} $<TARGET_FILE:dtf> bench --end-to-end-only --repeats 1 --threads 1)
  set_tests_properties(cli.bench_from_another_folder PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_ONE_THREAD}"
                       PASS_REGULAR_EXPRESSION "end to end \\(detector \\+ peaks \\+ pose\\): [0-9.]+ m?s = [0-9.]+ FPS")
  # `cmake --install` into a fresh prefix: the installed programs read PREFIX/share/dtf/assets.
  add_test(NAME cli.installed_programs_find_their_assets
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/installed_programs.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${DTF_DEMO_FRAME})
  set_tests_properties(cli.installed_programs_find_their_assets PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_ONE_THREAD}"
                       PASS_REGULAR_EXPRESSION "installed programs read .*/share/dtf/assets")

  # A frame named by one of its files (what tab completion gives) is the frame.
  add_test(NAME cli.detect_frame_given_as_a_file
           COMMAND $<TARGET_FILE:dtf> detect --no-pose --frame ${DTF_DEMO_FRAME}_color.png --out ${DTF_BAD}/frame-file.json --threads 1)
  set_tests_properties(cli.detect_frame_given_as_a_file PROPERTIES TIMEOUT 120 ENVIRONMENT "${DTF_ONE_THREAD}"
                       PASS_REGULAR_EXPRESSION "object\\(s\\) in [^ ]*clean/0000; written")

  # Old flag names fail, naming the new one.
  dtf_bad_input(renamed_detect_model "--model was renamed to --detector" $<TARGET_FILE:dtf> detect --frame ${DTF_DEMO_FRAME}
                --model ${DTF_ASSETS}/detector --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_input(renamed_field_model "--model was renamed to --field" $<TARGET_FILE:dtf> field mesh --model ${DTF_ASSETS}/field/model
                --category mug --out ${DTF_BAD}/m.glb --threads 1)
  dtf_bad_input(renamed_bench_frames "--frames was renamed to --frames-dir" $<TARGET_FILE:dtf> bench --end-to-end-only
                --frames ${DTF_ASSETS}/demo --repeats 1 --threads 1)
  dtf_bad_input(renamed_pictures_out_dir "--out-dir was renamed to --out" $<TARGET_FILE:dtf> field pictures
                --data ${DTF_BAD} --out-dir ${DTF_BAD}/pictures --threads 1)

  # Options the chosen run does not read are refused, by name.
  dtf_bad_input(eval_detector_options_under_gt_masks "--masks gt: does not read --detector-mirror" $<TARGET_FILE:dtf> eval
                pipeline --data ${DTF_BAD} --masks gt --detector-mirror on --out ${DTF_BAD}/e.json --threads 1)

  # An output in a folder that does not exist fails before the work, naming the folder.
  dtf_bad_input(detect_out_folder_missing "no/such: no such folder [(]--out" $<TARGET_FILE:dtf> detect --no-pose
                --frame ${DTF_DEMO_FRAME} --out ${DTF_BAD}/no/such/r.json --threads 1)
  dtf_bad_input(detect_boxes_folder_missing "no/such: no such folder [(]--boxes" $<TARGET_FILE:dtf> detect
                --frame ${DTF_DEMO_FRAME} --out ${DTF_BAD}/r.json --boxes ${DTF_BAD}/no/such/b.png --threads 1)
  dtf_bad_input(eval_out_folder_missing "no/such: no such folder [(]--out" $<TARGET_FILE:dtf> eval detector --data ${DTF_BAD}
                --out ${DTF_BAD}/no/such/e.json --threads 1)
  dtf_bad_input(field_out_folder_missing "no/such: no such folder [(]--out" $<TARGET_FILE:dtf> field mesh --category mug
                --res 16 --out ${DTF_BAD}/no/such/m.glb --threads 1)
  dtf_bad_input(bench_out_folder_missing "no/such: no such folder [(]--out" $<TARGET_FILE:dtf> bench --end-to-end-only
                --out ${DTF_BAD}/no/such/b.json --repeats 1 --threads 1)
  # The shipped contact sheet is a tracked file: no default that overwrites it.
  dtf_bad_input(shapes_sheet_needs_out "--out is required" $<TARGET_FILE:dtf> shapes sheet)

  # A command that needs a subcommand shows its help.
  dtf_bad_input(bare_dtf "Subcommands:" $<TARGET_FILE:dtf>)
  dtf_bad_input(bare_dtf_train "Subcommands:" $<TARGET_FILE:dtf> train)

  # Defaults in --help.
  dtf_help_defaults(
          "synth|--scenes INT=10"
          "synth instances|--per-category INT=10"
          "synth sheet|--frames INT.*=2"
          "shapes sheet|--per-category INT.*=5"
          "field mesh|--res INT.*=[0-9]+"
          "train field|--split TEXT=train"
          "metrics|--iou TEXT.*=exact")
endif()

# `dtf synth` writes what the frames need and says what it wrote: the meshes, no SDF samples
# unless --sdf-samples asks for them.
if(TARGET dtf)
  add_test(NAME cli.synth_says_what_it_writes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_elsewhere.sh bash -c
                   "\"$0\" synth --out set --split test --scenes 0 --per-category 1 --threads 1 && ( ls set/instances/test/*.sdf > /dev/null 2>&1 && echo SDF-WRITTEN || true )"
                   $<TARGET_FILE:dtf>)
  set_tests_properties(cli.synth_says_what_it_writes PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "instances: 6 meshes [(][0-9.]+ MB: .*no SDF samples [(]add --sdf-samples"
                       FAIL_REGULAR_EXPRESSION "SDF-WRITTEN")
endif()
