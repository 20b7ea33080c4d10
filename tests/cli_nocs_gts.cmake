# scripts/nocs_gts_to_json.py, the converter of the published NOCS ground truth (the gts pickles):
# its help names the fields it reads, and a missing input stops it with the path named. The
# pickle -> JSON -> readPublishedGtTable round trip is tests/core/nocs_published_gt_test.cpp.
# Debian's interpreter: it has python3-numpy (scripts/debian-packages.txt), a pyenv one may not.
find_program(DTF_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT DTF_DEBIAN_PYTHON3)
  find_program(DTF_DEBIAN_PYTHON3 python3)
endif()
if(DTF_DEBIAN_PYTHON3)
  set(dtf_gts_script ${PROJECT_SOURCE_DIR}/scripts/nocs_gts_to_json.py)
  add_test(NAME cli.nocs_gts_help COMMAND ${DTF_DEBIAN_PYTHON3} ${dtf_gts_script} --help)
  set_tests_properties(cli.nocs_gts_help PROPERTIES
                       PASS_REGULAR_EXPRESSION "gt_class_ids.*gt_bboxes.*gt_RTs.*gt_scales.*gt_handle_visibility")
  # Exit status 1 and the message naming the path (dtf_bad_input: tests/cli.cmake).
  if(COMMAND dtf_bad_input)
    dtf_bad_input(nocs_gts_missing_input "no_such_gts_folder: no such file or folder" ${DTF_DEBIAN_PYTHON3}
                  ${dtf_gts_script} --out ${PROJECT_BINARY_DIR}/test-tmp/gts_never.json
                  ${PROJECT_BINARY_DIR}/test-tmp/no_such_gts_folder)
  endif()
endif()
