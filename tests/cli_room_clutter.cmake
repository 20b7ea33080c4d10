# `dtf synth --randomize room,clutter` through the real program: the same seed writes the same
# frames, every frame lists clutter (class 0) in meta.txt and none of it in gt.json.
if(TARGET dtf)
  add_test(NAME cli.synth_randomize_room_clutter
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_elsewhere.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/synth_room_clutter.sh
                   $<TARGET_FILE:dtf>)
  set_tests_properties(cli.synth_randomize_room_clutter PROPERTIES TIMEOUT 300
                       PASS_REGULAR_EXPRESSION "SAME-SEED-SAME-FRAMES.*CHECKED"
                       FAIL_REGULAR_EXPRESSION "NO-CLUTTER|CLUTTER-IN-GT|differ|Only in")
endif()
