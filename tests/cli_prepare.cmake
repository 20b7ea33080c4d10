# `dtf prepare nocs` through the real command line, on a tree in the published NOCS layouts made
# on the fly from the demo data (tests/tools/nocs_fixture_tree.cpp; tests/cli/prepare_nocs.sh runs
# each step): the whole preparation, a resumed run, the thread count, a broken frame, and the
# trainer and the evaluation on the prepared set.
if(TARGET dtf)
  add_executable(dtf_nocs_fixture_tree ${CMAKE_CURRENT_SOURCE_DIR}/tools/nocs_fixture_tree.cpp
                                       ${CMAKE_CURRENT_SOURCE_DIR}/common/nocs_fixture.cpp)
  target_link_libraries(dtf_nocs_fixture_tree PRIVATE dtf_core)
  target_compile_definitions(dtf_nocs_fixture_tree PRIVATE DTF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(dtf_nocs_fixture_tree PRIVATE -Wall -Wextra)

  set(DTF_PREPARE_WORK ${CMAKE_CURRENT_BINARY_DIR}/prepare-nocs)
  set(DTF_PREPARE_SH ${CMAKE_CURRENT_SOURCE_DIR}/cli/prepare_nocs.sh)
  # step, regex on success
  function(dtf_prepare_step step regex)
    add_test(NAME cli.prepare_nocs.${step}
             COMMAND ${DTF_PREPARE_SH} ${step} $<TARGET_FILE:dtf> $<TARGET_FILE:dtf_nocs_fixture_tree>
                     ${PROJECT_SOURCE_DIR}/assets ${DTF_PREPARE_WORK})
    set_tests_properties(cli.prepare_nocs.${step} PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "${regex}"
                         ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  endfunction()
  foreach(step setup end_to_end resume threads broken_frame gts train eval)
    string(REPLACE "_" "-" done_word "${step}")
    dtf_prepare_step(${step} "${done_word}-ok")
  endforeach()
  set_tests_properties(cli.prepare_nocs.setup PROPERTIES FIXTURES_SETUP prepare_nocs_tree)
  set_tests_properties(cli.prepare_nocs.end_to_end PROPERTIES FIXTURES_REQUIRED prepare_nocs_tree FIXTURES_SETUP prepare_nocs_out)
  set_tests_properties(cli.prepare_nocs.broken_frame cli.prepare_nocs.gts PROPERTIES FIXTURES_REQUIRED prepare_nocs_tree)
  set_tests_properties(cli.prepare_nocs.resume cli.prepare_nocs.threads cli.prepare_nocs.train cli.prepare_nocs.eval
                       PROPERTIES FIXTURES_REQUIRED "prepare_nocs_tree;prepare_nocs_out")
  # The resumed run checks that nothing was rewritten: not while another step writes beside it.
  set_tests_properties(cli.prepare_nocs.resume cli.prepare_nocs.threads cli.prepare_nocs.train cli.prepare_nocs.eval
                       PROPERTIES RESOURCE_LOCK prepare_nocs_out)

  if(COMMAND dtf_bad_input)
    dtf_bad_input(prepare_nocs_nothing_there "nothing could be prepared: .*camera/train" $<TARGET_FILE:dtf> prepare nocs
                  --root ${DTF_PREPARE_WORK}-empty-root --out ${DTF_PREPARE_WORK}-empty-out --threads 1)
    dtf_bad_input(prepare_nocs_unknown_split "--splits.*camera_tran" $<TARGET_FILE:dtf> prepare nocs
                  --root ${PROJECT_SOURCE_DIR} --out ${DTF_PREPARE_WORK}-never --splits camera_tran)
    file(MAKE_DIRECTORY ${DTF_PREPARE_WORK}-empty-root)
  endif()
  if(COMMAND dtf_help_defaults)
    dtf_help_defaults("prepare nocs|--splits TEXT=.camera_train,camera_val,real_train,real_test..*--threads INT=2.*--max-frames INT=0")
  endif()
endif()
