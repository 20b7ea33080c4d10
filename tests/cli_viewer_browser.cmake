# The file browser (File > Open...): its panel on a fixed folder as a golden picture of the real
# program (tolerance in tests/cli/compare_png.py, as tests/render/golden_image.h), and --browse on
# a path that is not there as an error naming it.
if(TARGET dtf-viewer)
  find_program(DTF_BROWSER_PYTHON3 python3)  # standard library only (scripts/png_read.py)
  if(DTF_BROWSER_PYTHON3)
    add_test(NAME cli.viewer_browser_golden
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/viewer_browser_golden.sh $<TARGET_FILE:dtf-viewer>
                     ${PROJECT_SOURCE_DIR}/assets ${CMAKE_CURRENT_SOURCE_DIR}/render/golden/viewer_file_browser.png
                     ${CMAKE_CURRENT_BINARY_DIR}/golden-output/viewer_file_browser.png ${DTF_BROWSER_PYTHON3})
    set_tests_properties(cli.viewer_browser_golden PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
  endif()
  if(DEFINED DTF_EXPECT)
    dtf_bad_input(viewer_browse_missing "nowhere/at/all: --browse: no such folder, frame or file" $<TARGET_FILE:dtf-viewer>
                  --headless --no-demo --frames 1 --size 320x200 --screenshot ${DTF_BAD}/browse.png --browse ${DTF_BAD}/nowhere/at/all)
  endif()
endif()
