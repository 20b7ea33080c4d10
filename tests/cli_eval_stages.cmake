# `dtf eval` per stage: `dtf eval detector` and `dtf eval pipeline`, each with only its own
# options. The old `--stage X` fails naming the new spelling; a pipeline option given to the
# detector stage fails naming the stage that reads it; both stages and the viewer show the
# pipeline's defaults in --help.
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_STAGES_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
  set(DTF_STAGES_DIR ${CMAKE_CURRENT_BINARY_DIR}/eval-stages)
  file(MAKE_DIRECTORY ${DTF_STAGES_DIR})
  add_test(NAME cli.eval_stage_option_names_the_subcommand
           COMMAND ${DTF_STAGES_EXPECT} "--stage pipeline is now a subcommand: dtf eval pipeline"
                   $<TARGET_FILE:dtf> eval --stage pipeline --data ${DTF_STAGES_DIR} --out ${DTF_STAGES_DIR}/e.json)
  add_test(NAME cli.eval_detector_refuses_pipeline_options
           COMMAND ${DTF_STAGES_EXPECT} "--refine is an option of dtf eval pipeline, not of dtf eval detector"
                   $<TARGET_FILE:dtf> eval detector --data ${DTF_STAGES_DIR} --out ${DTF_STAGES_DIR}/e.json --refine 2
                   --category-check on --threads 1)
  add_test(NAME cli.eval_bare_lists_its_stages COMMAND ${DTF_STAGES_EXPECT} "detector.*pipeline|pipeline.*detector"
                   $<TARGET_FILE:dtf> eval)
  set_tests_properties(cli.eval_stage_option_names_the_subcommand cli.eval_detector_refuses_pipeline_options
                       cli.eval_bare_lists_its_stages PROPERTIES TIMEOUT 60)
  dtf_help_defaults(
          "eval pipeline|--heading-check TEXT.*=auto"
          "eval detector|--detector-mirror TEXT.*=auto"
          "detect|--pose-subsets INT.*=4"
          "bench|--refine INT.*=2")
  add_test(NAME cli.help_defaults.viewer_pipeline COMMAND $<TARGET_FILE:dtf-viewer> --help)
  set_tests_properties(cli.help_defaults.viewer_pipeline PROPERTIES PASS_REGULAR_EXPRESSION "--mug-heading TEXT.*=auto")
endif()
