# `dtf depth-stats` through the real program: on a generated real-style frame (by prefix, by one
# of its files and as a folder) it prints the pooled row and writes its JSON; an unreadable depth
# file, a missing frame, an empty folder and a bad --depth-scale stop with errors naming them.
if(TARGET dtf AND DEFINED DTF_EXPECT)
  set(DTF_DS ${CMAKE_CURRENT_BINARY_DIR}/depth-stats)
  set(DTF_DS_FRAME ${PROJECT_SOURCE_DIR}/assets/demo/real/0000)
  macro(dtf_depth_stats_test name)
    add_test(NAME cli.depth_stats.${name} COMMAND ${ARGN})
    set_tests_properties(cli.depth_stats.${name} PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED depth_stats)
  endmacro()
  add_test(NAME cli.depth_stats.setup COMMAND bash -c
           "rm -rf \"$0\" && mkdir -p \"$0/bad\" \"$0/empty\" && cp \"$1_color.png\" \"$0/bad/0000_color.png\" && echo 'not a png' > \"$0/bad/0000_depth.png\""
           ${DTF_DS} ${DTF_DS_FRAME})
  set_tests_properties(cli.depth_stats.setup PROPERTIES FIXTURES_SETUP depth_stats)
  dtf_depth_stats_test(prefix_and_json bash -c
                       "\"$0\" depth-stats \"$1\" --out \"$2/one.json\" | grep -q '^all (1 frames)' && grep -q '\"hole_fraction\"' \"$2/one.json\" && grep -q '\"plane_noise_mm\"' \"$2/one.json\""
                       $<TARGET_FILE:dtf> ${DTF_DS_FRAME} ${DTF_DS})
  dtf_depth_stats_test(file_and_folder bash -c
                       "\"$0\" depth-stats \"$1_depth.png\" \"$2\" | grep -q '^all (5 frames)'"
                       $<TARGET_FILE:dtf> ${DTF_DS_FRAME} ${PROJECT_SOURCE_DIR}/assets/demo/real)
  macro(dtf_depth_stats_error name regex)
    dtf_bad_input(depth_stats_${name} "${regex}" ${ARGN})
    set_tests_properties(cli.bad.depth_stats_${name} PROPERTIES FIXTURES_REQUIRED depth_stats)
  endmacro()
  dtf_depth_stats_error(bad_depth_file "bad/0000_depth.png" $<TARGET_FILE:dtf> depth-stats ${DTF_DS}/bad/0000)
  dtf_depth_stats_error(missing_frame "nope/0000_color.png" $<TARGET_FILE:dtf> depth-stats ${DTF_DS}/nope/0000)
  dtf_depth_stats_error(empty_folder "empty: no frames" $<TARGET_FILE:dtf> depth-stats ${DTF_DS}/empty)
  dtf_depth_stats_error(depth_scale "--depth-scale: must be a positive number" $<TARGET_FILE:dtf> depth-stats
                        ${DTF_DS_FRAME} --depth-scale 0)
  dtf_depth_stats_error(no_output_folder "nofolder: no such folder" $<TARGET_FILE:dtf> depth-stats ${DTF_DS_FRAME}
                        --out ${DTF_DS}/nofolder/s.json)
endif()
if(TARGET dtf AND DEFINED DTF_EXPECT)
  # A crop to 0.5 m leaves (almost) no reading of the demo frame: the hole fraction reaches 1.
  dtf_depth_stats_test(max_depth bash -c "\"$0\" depth-stats \"$1\" --max-depth 0.5 | grep -q '^all (1 frames) *1.000 '"
                       $<TARGET_FILE:dtf> ${DTF_DS_FRAME})
  dtf_depth_stats_error(max_depth_negative "--max-depth: must be 0" $<TARGET_FILE:dtf> depth-stats ${DTF_DS_FRAME}
                        --max-depth -1)
  dtf_help_defaults("depth-stats|--max-depth FLOAT=0")
endif()
