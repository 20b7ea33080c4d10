# The viewer through real input: its window under xvfb-run driven by xdotool's X events (type a
# path, tap D, click an object, drag a slider, undo, copy and paste the camera, Esc), checked
# through --state-out. Once at full speed and once sleeping 150 ms a frame, where input that is
# polled instead of queued gets lost. Skipped (status 77) without xvfb-run or xdotool.
if(TARGET dtf-viewer)
  foreach(sleep_ms 0 150)
    add_test(NAME viewer.gui_input_sleep${sleep_ms}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/viewer_gui.sh $<TARGET_FILE:dtf-viewer>
                     ${PROJECT_SOURCE_DIR}/assets/demo/clean ${CMAKE_CURRENT_BINARY_DIR}/viewer-gui-${sleep_ms}
                     ${sleep_ms} ${PROJECT_SOURCE_DIR})
    set_tests_properties(viewer.gui_input_sleep${sleep_ms} PROPERTIES LABELS gui TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
endif()
