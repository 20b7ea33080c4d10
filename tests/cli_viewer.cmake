# The viewer's command line: what used to pass silently is an error naming the flag, and the
# help shows the defaults.
if(TARGET dtf-viewer AND DEFINED DTF_EXPECT)
  # Headless without a picture to write drew three frames into memory and exited 0.
  dtf_bad_input(viewer_headless_without_screenshot "--headless renders offscreen and shows nothing: add --screenshot"
                $<TARGET_FILE:dtf-viewer> --headless --size 320x200 ${DTF_DEMO_FRAME})
  # An object number beyond the frame's objects selected nothing without a word.
  dtf_bad_input(viewer_select_out_of_range "--select 99: the frame has 6 ground-truth object[(]s[)] [(]0..5[)]"
                $<TARGET_FILE:dtf-viewer> --headless --frames 1 --size 320x200 --screenshot ${DTF_BAD}/select.png
                --select 99 ${DTF_DEMO_FRAME})
  add_test(NAME cli.viewer_help_shows_defaults COMMAND $<TARGET_FILE:dtf-viewer> --help)
  set_tests_properties(cli.viewer_help_shows_defaults PROPERTIES
                       PASS_REGULAR_EXPRESSION "--refine INT:INT in [[]0 - 10[]]=0.*--frames INT:NONNEGATIVE=0|--frames INT:NONNEGATIVE=0.*--refine INT:INT in [[]0 - 10[]]=0")
endif()
