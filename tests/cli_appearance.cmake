# `dtf synth --randomize appearance` through the real program: the same seed writes the same
# frames; against the plain run only the colour pictures change (masks, coordinates, depth,
# gt.json and meta.txt are the layout's), and every colour picture does.
if(TARGET dtf)
  add_test(NAME cli.synth_randomize_appearance
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_elsewhere.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/synth_appearance.sh
                   $<TARGET_FILE:dtf>)
  set_tests_properties(cli.synth_randomize_appearance PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "SAME-SEED-SAME-FRAMES.*CHECKED"
                       FAIL_REGULAR_EXPRESSION "COLOUR-UNCHANGED|GROUND-TRUTH-CHANGED|differ|Only in")
endif()
