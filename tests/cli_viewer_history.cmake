# The viewer's scripted shape edits (--edit-steps, --undo): a headless run leaves the history its
# --state-out reports, and bad steps are errors naming the step. The History panel's golden
# picture is tests/app/viewer_history_test.cpp's (tests/render/golden/viewer_history.png).
if(TARGET dtf-viewer AND DEFINED DTF_EXPECT)
  set(DTF_HISTORY_OUT ${CMAKE_CURRENT_BINARY_DIR}/viewer-history)
  file(MAKE_DIRECTORY ${DTF_HISTORY_OUT})
  # Four edits, one undone: three to undo, one to redo.
  add_test(NAME cli.viewer_history_scripted
           COMMAND sh -c "\"$0\" --headless --no-demo --size 800x500 --edit mug --edit-steps pc1=1.5,pc2=-1,template=bowl,pc1=-0.5 --undo 1 --panel editor --panel history --screenshot \"$1/history.png\" --state-out \"$1/state.json\" && grep -q '\"undo_depth\": 3' \"$1/state.json\" && grep -q '\"redo_depth\": 1' \"$1/state.json\""
                   $<TARGET_FILE:dtf-viewer> ${DTF_HISTORY_OUT})
  set_tests_properties(cli.viewer_history_scripted PROPERTIES TIMEOUT 120)
  dtf_bad_input(viewer_edit_steps_without_editor "--edit-steps pc1=1: the code editor is not open"
                $<TARGET_FILE:dtf-viewer> --headless --no-demo --frames 1 --size 320x200 --screenshot ${DTF_HISTORY_OUT}/bad.png
                --edit-steps pc1=1)
  dtf_bad_input(viewer_edit_steps_unknown "--edit-steps twist=3: expected pcK=V"
                $<TARGET_FILE:dtf-viewer> --headless --no-demo --frames 1 --size 320x200 --screenshot ${DTF_HISTORY_OUT}/bad.png
                --edit mug --edit-steps twist=3)
  dtf_bad_input(viewer_undo_too_many "--undo 3: only 1 edit[(]s[)] to undo"
                $<TARGET_FILE:dtf-viewer> --headless --no-demo --frames 1 --size 320x200 --screenshot ${DTF_HISTORY_OUT}/bad.png
                --edit mug --edit-steps pc1=1 --undo 3)
endif()
