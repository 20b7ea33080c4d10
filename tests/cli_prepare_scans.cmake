# `dtf prepare scans` + `dtf synth --scans`: a tiny scan folder made on the fly (a Kd mug, a
# textured clutter board) reaches the frames' gt.json, masks and meta.txt (tests/cli/prepare_scans.sh).
find_program(DTF_SCANS_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)  # Debian's: it has numpy
if(NOT DTF_SCANS_PYTHON3)
  find_program(DTF_SCANS_PYTHON3 python3)
endif()
if(TARGET dtf AND DTF_SCANS_PYTHON3)
  set(DTF_PREPARE_SCANS_WORK ${CMAKE_CURRENT_BINARY_DIR}/prepare-scans)
  add_test(NAME cli.prepare_scans.end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/prepare_scans.sh $<TARGET_FILE:dtf> ${DTF_PREPARE_SCANS_WORK}
                   ${DTF_SCANS_PYTHON3} ${PROJECT_SOURCE_DIR}/assets/demo/clean/0000_color.png)
  set_tests_properties(cli.prepare_scans.end_to_end PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "prepare-scans-ok"
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  if(COMMAND dtf_bad_input)
    file(WRITE ${DTF_PREPARE_SCANS_WORK}-bad/list.json
         "{\"meshes\": [{\"name\": \"a\", \"file\": \"a.obj\", \"category\": \"teapot\", \"up\": \"+z\"}]}\n")
    dtf_bad_input(prepare_scans_unknown_category "list.json mesh 0: unknown category 'teapot'" $<TARGET_FILE:dtf>
                  prepare scans --list ${DTF_PREPARE_SCANS_WORK}-bad/list.json --out ${DTF_PREPARE_SCANS_WORK}-bad/out)
    dtf_bad_input(synth_scans_missing_index "index.json" $<TARGET_FILE:dtf>
                  synth --out ${DTF_PREPARE_SCANS_WORK}-bad/synth --scenes 1 --per-category 1 --mesh-resolution 16
                  --scene-mesh-resolution 16 --scans ${DTF_PREPARE_SCANS_WORK}-bad/no_scans)
  endif()
endif()
