# The viewer's camera, UI-scale and screenshot flags through the real command line: a bad
# --camera exits 2 naming the JSON's problem or the file before any window opens; a good one, with
# a transparent supersampled 3D-view screenshot, writes an RGBA PNG; the help shows the defaults.
if(TARGET dtf-viewer)
  set(DTF_CAM ${CMAKE_CURRENT_BINARY_DIR}/viewer-camera)
  set(DTF_CAM_DEMO ${PROJECT_SOURCE_DIR}/assets/demo/clean/0000)
  file(MAKE_DIRECTORY ${DTF_CAM})
  file(WRITE ${DTF_CAM}/view.json "{\"view\":\"scene\",\"target\":[0,0.05,0.85],\"distance\":0.9,\"yaw_deg\":35,\"pitch_deg\":30}\n")
  # name | regex | arguments: the viewer must exit 2 and print the regex.
  function(dtf_viewer_camera_error name regex)
    add_test(NAME cli.viewer_camera.${name}
             COMMAND bash -c "out=$('$<TARGET_FILE:dtf-viewer>' \"$@\" 2>&1); rc=$?; printf '%s\\n' \"$out\"; echo \"exit status $rc\"; [ $rc -eq 2 ] && printf '%s' \"$out\" | grep -Eq -- '${regex}'"
                     _ ${ARGN})
    set_tests_properties(cli.viewer_camera.${name} PROPERTIES TIMEOUT 60)
  endfunction()
  dtf_viewer_camera_error(inline_missing_distance "--camera: camera JSON: missing \"distance\""
                          --headless --frames 1 --size 320x200 --screenshot ${DTF_CAM}/x.png
                          --camera "{\"target\":[0,0,1],\"yaw_deg\":0,\"pitch_deg\":0}" ${DTF_CAM_DEMO})
  dtf_viewer_camera_error(missing_file "nowhere/view.json" --headless --frames 1 --size 320x200
                          --screenshot ${DTF_CAM}/x.png --camera ${DTF_CAM}/nowhere/view.json ${DTF_CAM_DEMO})
  dtf_viewer_camera_error(pitch_out_of_range "\"pitch_deg\" must be within" --headless --frames 1 --size 320x200
                          --screenshot ${DTF_CAM}/x.png
                          --camera "{\"target\":[0,0,1],\"distance\":1,\"yaw_deg\":0,\"pitch_deg\":120}" ${DTF_CAM_DEMO})
  add_test(NAME cli.viewer_camera.bad_supersample COMMAND $<TARGET_FILE:dtf-viewer> --headless --supersample 3)
  set_tests_properties(cli.viewer_camera.bad_supersample PROPERTIES WILL_FAIL TRUE)
  add_test(NAME cli.viewer_camera.bad_ui_scale COMMAND $<TARGET_FILE:dtf-viewer> --headless --ui-scale 9)
  set_tests_properties(cli.viewer_camera.bad_ui_scale PROPERTIES WILL_FAIL TRUE)

  add_test(NAME cli.viewer_camera.transparent_supersampled_view
           COMMAND $<TARGET_FILE:dtf-viewer> --headless --frames 2 --size 320x240 --camera ${DTF_CAM}/view.json
                   --screenshot-scope view --transparent --supersample 4 --ui-scale 2
                   --screenshot ${DTF_CAM}/transparent.png ${DTF_CAM_DEMO})
  set_tests_properties(cli.viewer_camera.transparent_supersampled_view PROPERTIES TIMEOUT 120
                       FIXTURES_SETUP viewer_camera_png PASS_REGULAR_EXPRESSION "wrote .*transparent.png")
  add_test(NAME cli.viewer_camera.transparent_is_rgba
           COMMAND ${CMAKE_COMMAND} -DFILE=${DTF_CAM}/transparent.png -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_png_rgba.cmake)
  set_tests_properties(cli.viewer_camera.transparent_is_rgba PROPERTIES FIXTURES_REQUIRED viewer_camera_png)

  add_test(NAME cli.viewer_camera.help_shows_defaults COMMAND $<TARGET_FILE:dtf-viewer> --help)
  set_tests_properties(cli.viewer_camera.help_shows_defaults PROPERTIES
                       PASS_REGULAR_EXPRESSION "--ui-scale FLOAT:0 or 0.5..4=0.*--screenshot-scope TEXT:{full,view}=full.*--supersample INT:{1,2,4}=1")
endif()
