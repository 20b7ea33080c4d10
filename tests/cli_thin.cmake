# The field's thin parts and its commands' progress: `dtf field thin-parts` measures a fresh
# instance set and prints its per-category table, `dtf field fit` shows progress with an ETA and a
# rounded time, and the pictures and meshes a user looks at default to 128^3 (at 64^3 the field's
# mug walls and laptop lids fall between grid points and come out as slats).
if(TARGET dtf)
  add_test(NAME cli.field_thin_parts_and_progress
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/field_thin_parts.sh $<TARGET_FILE:dtf>)
  set_tests_properties(cli.field_thin_parts_and_progress PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1"
                       PASS_REGULAR_EXPRESSION "thin parts \\(fit, mesh, measure\\).*ETA.*sparse-128.*\nlaptop +1 +1.00/1.00 .*\nmug .*\nall +6 .*json has both extractions.*fit .*150/150.*ETA.*\nfitted a mug code to [0-9]+ points in 150 steps, [0-9.]+ m?s \\(loss")
  add_test(NAME cli.field_pictures_default_resolution COMMAND $<TARGET_FILE:dtf> field pictures --help)
  set_tests_properties(cli.field_pictures_default_resolution PROPERTIES PASS_REGULAR_EXPRESSION "--res INT[^=\n]*=128")
  add_test(NAME cli.field_mesh_default_resolution COMMAND $<TARGET_FILE:dtf> field mesh --help)
  set_tests_properties(cli.field_mesh_default_resolution PROPERTIES PASS_REGULAR_EXPRESSION "--res INT[^=\n]*=128")
  dtf_bad_input(thin_parts_missing_data "nowhere" $<TARGET_FILE:dtf> field thin-parts --data ${DTF_BAD}/nowhere
                --out ${DTF_BAD}/thin.json --threads 1)
endif()
