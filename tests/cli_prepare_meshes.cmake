# `dtf prepare meshes`: a user's own mesh (z up, its own unit) becomes a data set instance that
# the field's shape benchmark reads (tests/cli/prepare_meshes.sh); a bad list names itself.
if(TARGET dtf)
  set(DTF_PREPARE_MESHES_WORK ${CMAKE_CURRENT_BINARY_DIR}/prepare-meshes)
  add_test(NAME cli.prepare_meshes.end_to_end
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/prepare_meshes.sh $<TARGET_FILE:dtf> ${DTF_PREPARE_MESHES_WORK})
  set_tests_properties(cli.prepare_meshes.end_to_end PROPERTIES TIMEOUT 300 PASS_REGULAR_EXPRESSION "prepare-meshes-ok"
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  if(COMMAND dtf_bad_input)
    file(WRITE ${DTF_PREPARE_MESHES_WORK}-bad/list.json
         "{\"meshes\": [{\"name\": \"a\", \"file\": \"a.obj\", \"category\": \"teapot\", \"up\": \"+z\"}]}\n")
    dtf_bad_input(prepare_meshes_unknown_category "list.json mesh 0: unknown category 'teapot'" $<TARGET_FILE:dtf>
                  prepare meshes --list ${DTF_PREPARE_MESHES_WORK}-bad/list.json --out ${DTF_PREPARE_MESHES_WORK}-bad/out)
    file(WRITE ${DTF_PREPARE_MESHES_WORK}-bad/axis.json
         "{\"meshes\": [{\"name\": \"a\", \"file\": \"a.obj\", \"category\": \"mug\", \"up\": \"up\"}]}\n")
    dtf_bad_input(prepare_meshes_bad_axis "axis.json mesh 0: \"up\" is 'up'" $<TARGET_FILE:dtf>
                  prepare meshes --list ${DTF_PREPARE_MESHES_WORK}-bad/axis.json --out ${DTF_PREPARE_MESHES_WORK}-bad/out)
  endif()
endif()
