# Bad input that used to pass silently or hang, through the real programs: a photo as depth, a
# depth file that never ends, an intrinsics.json that exists but cannot be read, and a metrics
# output that is one of its inputs. Frames come from tests/cli/make_bad_frames.sh.
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_BAD_FRAMES ${DTF_BAD}/frames)
  add_test(NAME cli.bad.setup_bad_frames COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_bad_frames.sh ${DTF_ASSETS} ${DTF_BAD_FRAMES})
  set_tests_properties(cli.bad.setup_bad_frames PROPERTIES FIXTURES_SETUP bad_frames)
  # A TIMEOUT shorter than the macro's: a reader that blocks on the FIFO or reads /dev/urandom
  # fails here instead of holding the suite.
  macro(dtf_bad_frame name regex)
    dtf_bad_input(${name} "${regex}" ${ARGN})
    set_tests_properties(cli.bad.${name} PROPERTIES FIXTURES_REQUIRED bad_frames TIMEOUT 60)
  endmacro()
  dtf_bad_frame(detect_photo_as_depth "photo-depth/0000_depth.png: .*not zero.*colour picture" $<TARGET_FILE:dtf> detect
                --no-pose --detector ${DTF_ASSETS}/detector --frame ${DTF_BAD_FRAMES}/photo-depth/0000 --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_frame(detect_depth_is_fifo "fifo-depth/0000_depth.png: is a FIFO" $<TARGET_FILE:dtf> detect
                --no-pose --detector ${DTF_ASSETS}/detector --frame ${DTF_BAD_FRAMES}/fifo-depth/0000 --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_frame(viewer_depth_is_fifo "fifo-depth/0000_depth.png: is a FIFO" $<TARGET_FILE:dtf-viewer> --headless
                --frames 1 --size 320x200 --screenshot ${DTF_BAD}/v.png ${DTF_BAD_FRAMES}/fifo-depth/0000)
  dtf_bad_frame(viewer_depth_is_urandom "urandom-depth/0000_depth.png: is a device" $<TARGET_FILE:dtf-viewer> --headless
                --frames 1 --size 320x200 --screenshot ${DTF_BAD}/v.png ${DTF_BAD_FRAMES}/urandom-depth/0000)
  dtf_bad_frame(detect_intrinsics_is_folder "folder-intrinsics/intrinsics.json: is a folder" $<TARGET_FILE:dtf> detect
                --no-pose --detector ${DTF_ASSETS}/detector --frame ${DTF_BAD_FRAMES}/folder-intrinsics/0000 --out ${DTF_BAD}/r.json --threads 1)
  dtf_bad_frame(viewer_intrinsics_link_loop "loop-intrinsics/intrinsics.json: is a symbolic link that cannot be followed"
                $<TARGET_FILE:dtf-viewer> --headless --frames 1 --size 320x200 --screenshot ${DTF_BAD}/v.png
                ${DTF_BAD_FRAMES}/loop-intrinsics/0000)
  # --out naming an input (directly, or through another spelling of the same path) is refused
  # before anything is read or written.
  dtf_bad_frame(metrics_out_is_pred "--out .*pred.json: is the same file as --pred" $<TARGET_FILE:dtf> metrics
                --gt ${DTF_BAD_FRAMES}/metrics/gt.json --pred ${DTF_BAD_FRAMES}/metrics/pred.json
                --out ${DTF_BAD_FRAMES}/metrics/pred.json)
  dtf_bad_frame(metrics_out_is_gt "is the same file as --gt" $<TARGET_FILE:dtf> metrics
                --gt ${DTF_BAD_FRAMES}/metrics/gt.json --pred ${DTF_BAD_FRAMES}/metrics/pred.json
                --out ${DTF_BAD_FRAMES}/metrics/../metrics/gt.json)
endif()
