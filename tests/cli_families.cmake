# `dtf synth --families wide` through the real program: deterministic per seed, classic is the
# default, and the wide instances (files, index entries, the frames' meta.txt) carry their own
# <category>_wNNNN names.
if(TARGET dtf)
  add_test(NAME cli.synth_families_wide
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_elsewhere.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/synth_families.sh
                   $<TARGET_FILE:dtf>)
  set_tests_properties(cli.synth_families_wide PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "SAME-SEED-SAME-DATA.*CLASSIC-IS-DEFAULT.*WIDE-NAMES.*CHECKED"
                       FAIL_REGULAR_EXPRESSION "NOT-WIDE|differ|Only in")
endif()
