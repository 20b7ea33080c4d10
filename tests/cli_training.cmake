# Training through the real command line: Ctrl-C and SIGTERM write a checkpoint and print the
# command that resumes it (exit 130 / 143), --stop-after says that only a checkpoint is there, and
# a config's learning rate that can only diverge is refused when the config is read.
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_TRAIN_WORK ${CMAKE_CURRENT_BINARY_DIR}/train-cli)
  file(MAKE_DIRECTORY ${DTF_TRAIN_WORK})
  add_test(NAME cli.train_interrupt_checkpoints_and_resumes
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_interrupt.sh $<TARGET_FILE:dtf> ${DTF_ASSETS}
                   ${DTF_TRAIN_WORK}/interrupt)
  set_tests_properties(cli.train_interrupt_checkpoints_and_resumes PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

  set(DTF_STOP ${DTF_TRAIN_WORK}/stop-after)
  add_test(NAME cli.train_pose_stop_after_names_the_checkpoint
           COMMAND bash -c "set -e; rm -rf '${DTF_STOP}'; mkdir -p '${DTF_STOP}/set/scenes'; ln -s '${DTF_ASSETS}/demo/clean' '${DTF_STOP}/set/scenes/train'; mkdir -p '${DTF_STOP}/set/instances'; ln -s '${DTF_ASSETS}/demo/instances/test' '${DTF_STOP}/set/instances/train'
             '$<TARGET_FILE:dtf>' train pose --data '${DTF_STOP}/set' --config '${DTF_ASSETS}/pose/tiny.json' --field '${DTF_ASSETS}/field/model' --out '${DTF_STOP}/model' --stop-after 5 --threads 1 > '${DTF_STOP}/out.txt' 2> '${DTF_STOP}/err.txt'
             cat '${DTF_STOP}/err.txt'
             if grep -q 'model in' '${DTF_STOP}/out.txt'; then echo 'says model in'; exit 1; fi
             test ! -e '${DTF_STOP}/model/pose.pt'
             grep -Eq '^dtf: stopped at step 5 of 40 [(]--stop-after[)]; checkpoint in [^;]*/model/checkpoint; resume with:' '${DTF_STOP}/err.txt'
             if grep -A1 'resume with:' '${DTF_STOP}/err.txt' | tail -n 1 | grep -q -- '--stop-after'; then echo 'resumes with --stop-after'; exit 1; fi")
  set_tests_properties(cli.train_pose_stop_after_names_the_checkpoint PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

  file(WRITE ${DTF_TRAIN_WORK}/lr-huge.json "{\"training\": {\"lr\": 1e30}}\n")
  dtf_bad_input(train_classifier_huge_learning_rate "lr-huge.json training: field 'lr' is 1e[+]30: a learning rate must be in"
                $<TARGET_FILE:dtf> train classifier --data ${DTF_TRAIN_WORK}/nowhere --config ${DTF_TRAIN_WORK}/lr-huge.json
                --out ${DTF_TRAIN_WORK}/never --threads 1)
endif()
