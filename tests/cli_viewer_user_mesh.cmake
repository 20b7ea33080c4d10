# A mesh of the user's own through the real viewer: --mesh opens it in the shape view and, headless,
# fits the field's code to it before the first frame (its line gives the Chamfer distance of the
# fit); bad files fail naming the file. The mesh is the field's own mug_0002, so the fit must come
# back close (tests/app/viewer_user_mesh_test.cpp measures it and holds the golden picture).
if(TARGET dtf AND TARGET dtf-viewer AND DEFINED DTF_EXPECT)
  set(DTF_USER_MESH ${CMAKE_CURRENT_BINARY_DIR}/user-mesh)
  file(MAKE_DIRECTORY ${DTF_USER_MESH})
  add_test(NAME cli.viewer_user_mesh.make_mesh
           COMMAND $<TARGET_FILE:dtf> field mesh --field ${DTF_ASSETS}/field/model --instance mug_0002 --res 96
                   --threads 1 --out ${DTF_USER_MESH}/mug_0002.obj)
  set_tests_properties(cli.viewer_user_mesh.make_mesh PROPERTIES TIMEOUT 120 FIXTURES_SETUP viewer_user_mesh
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  # Chamfer x1e3 below 2 (measured 1.05 on the shipped field; two samplings of one surface: ~0.8).
  add_test(NAME cli.viewer_user_mesh.fit_headless
           COMMAND $<TARGET_FILE:dtf-viewer> --headless --no-demo --size 800x500 --panel editor
                   --mesh ${DTF_USER_MESH}/mug_0002.obj --screenshot ${DTF_USER_MESH}/fit.png)
  set_tests_properties(cli.viewer_user_mesh.fit_headless PROPERTIES TIMEOUT 180 FIXTURES_REQUIRED viewer_user_mesh
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1"
                       PASS_REGULAR_EXPRESSION "mug_0002.obj: fitted in [0-9]+ steps, [0-9.]+ s; Chamfer x1e3 [01][.][0-9]+")
  add_test(NAME cli.viewer_user_mesh.screenshot_is_png
           COMMAND ${CMAKE_COMMAND} -DFILE=${DTF_USER_MESH}/fit.png -P ${CMAKE_CURRENT_SOURCE_DIR}/render/bench/check_png.cmake)
  set_tests_properties(cli.viewer_user_mesh.screenshot_is_png PROPERTIES DEPENDS cli.viewer_user_mesh.fit_headless
                       FIXTURES_REQUIRED viewer_user_mesh)
  dtf_bad_input(viewer_mesh_missing "nope/mug.obj: no such file"
                $<TARGET_FILE:dtf-viewer> --headless --no-demo --size 320x200 --screenshot ${DTF_BAD}/m.png
                --mesh ${DTF_BAD}/nope/mug.obj)
  dtf_bad_input(viewer_mesh_not_a_mesh "frame.png: not a mesh file the shape view opens"
                $<TARGET_FILE:dtf-viewer> --headless --no-demo --size 320x200 --screenshot ${DTF_BAD}/m.png
                --mesh ${DTF_BAD}/frame.png)
  add_test(NAME cli.viewer_user_mesh.help_shows_defaults COMMAND $<TARGET_FILE:dtf-viewer> --help)
  set_tests_properties(cli.viewer_user_mesh.help_shows_defaults PROPERTIES PASS_REGULAR_EXPRESSION "--mesh-up TEXT:{y,z}=y|--mesh-up TEXT:[{]y,z[}] \\[y\\]")
endif()
