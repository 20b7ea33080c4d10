# The four trainers data-parallel through the real command line: each tiny config trained by one
# process and by two (`--procs 2`: Gloo on loopback, the same global batch and seed) logs the same
# losses. The field has no batch norm: its two runs agree to float-reduction rounding (measured:
# 8.5e-4 relative at most over its 500 steps, the first 300 equal to 6 digits; allowed 2e-3). The
# detector, classifier and pose nets have batch norms that normalise each rank's shard by its own
# statistics (as DistributedDataParallel without SyncBatchNorm), so their runs agree within a
# looser, batch-norm tolerance (measured at most: detector 0.108 relative on batches of 2 split
# 1 + 1, allowed 0.2; classifier 0.041, allowed 0.1; pose total and Chamfer 0.027, allowed 0.08;
# docs/SCALING.md). A pose run stopped at step 20 by two processes resumes in one: its first 20
# steps' rows are the two-process run's, the rest within 0.02 of it (measured 0.0034).
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_DIST ${CMAKE_CURRENT_BINARY_DIR}/train-distributed)
  set(DTF_SAME_LOGS ${CMAKE_CURRENT_SOURCE_DIR}/cli/same_loss_logs.sh)
  set(DTF_DIST_ENV "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

  add_test(NAME cli.train_field_two_processes_follow_one
           COMMAND bash -c "set -e; d='${DTF_DIST}/field'; rm -rf $d; mkdir -p $d/set/instances
             ln -s '${DTF_ASSETS}/demo/instances/test' $d/set/instances/train
             for n in 1 2; do
               '$<TARGET_FILE:dtf>' train field --data $d/set --config '${DTF_ASSETS}/field/tiny.json' --out $d/p$n --procs $n --threads 1 > $d/p$n.txt 2>&1 || { cat $d/p$n.txt; exit 1; }
             done
             test -e $d/p2/field.pt
             '${DTF_SAME_LOGS}' $d/p1/loss_log.csv $d/p2/loss_log.csv 4,5 2e-3 1e-6
             '$<TARGET_FILE:dtf>' train plot --log $d/p1/loss_log.csv --overlay $d/p2/loss_log.csv --names one two --out $d/both.png
             test -s $d/both.png
             if '$<TARGET_FILE:dtf>' train plot --log $d/p1/loss_log.csv --overlay $d/p2/loss_log.csv --names one 2> $d/names.txt; then exit 1; fi
             grep -q -- '--names: 1 names for 2 logs' $d/names.txt")
  set_tests_properties(cli.train_field_two_processes_follow_one PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_DIST_ENV}")

  add_test(NAME cli.train_detector_two_processes_follow_one
           COMMAND bash -c "set -e; d='${DTF_DIST}/detector'; rm -rf $d; mkdir -p $d/set/scenes
             ln -s '${DTF_ASSETS}/demo/clean' $d/set/scenes/train
             for n in 1 2; do
               '$<TARGET_FILE:dtf>' train detector --data $d/set --config '${DTF_ASSETS}/detector/train_config_tiny.json' --out $d/p$n --procs $n --threads 1 > $d/p$n.txt 2>&1 || { cat $d/p$n.txt; exit 1; }
             done
             test -e $d/p2/detector.pt
             '${DTF_SAME_LOGS}' $d/p1/training_log.csv $d/p2/training_log.csv 2,3,4,5 0.2 1e-4")
  set_tests_properties(cli.train_detector_two_processes_follow_one PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_DIST_ENV}")

  add_test(NAME cli.train_classifier_two_processes_follow_one
           COMMAND bash -c "set -e; d='${DTF_DIST}/classifier'; rm -rf $d; mkdir -p $d/set/scenes
             ln -s '${DTF_ASSETS}/demo/clean' $d/set/scenes/train
             for n in 1 2; do
               '$<TARGET_FILE:dtf>' train classifier --data $d/set --config '${DTF_ASSETS}/classifier/tiny.json' --out $d/p$n --procs $n --threads 1 > $d/p$n.txt 2>&1 || { cat $d/p$n.txt; exit 1; }
             done
             test -e $d/p2/classifier.pt
             '${DTF_SAME_LOGS}' $d/p1/log.csv $d/p2/log.csv 2 0.1")
  set_tests_properties(cli.train_classifier_two_processes_follow_one PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_DIST_ENV}")

  add_test(NAME cli.train_pose_two_processes_follow_one_and_resume_in_one
           COMMAND bash -c "set -e; d='${DTF_DIST}/pose'; rm -rf $d; mkdir -p $d/set/scenes $d/set/instances
             ln -s '${DTF_ASSETS}/demo/clean' $d/set/scenes/train; ln -s '${DTF_ASSETS}/demo/instances/test' $d/set/instances/train
             train() { '$<TARGET_FILE:dtf>' train pose --data $d/set --config '${DTF_ASSETS}/pose/tiny.json' --field '${DTF_ASSETS}/field/model' --threads 1 \"$@\"; }
             for n in 1 2; do
               train --out $d/p$n --procs $n > $d/p$n.txt 2>&1 || { cat $d/p$n.txt; exit 1; }
             done
             test -e $d/p2/pose.pt
             '${DTF_SAME_LOGS}' $d/p1/log.csv $d/p2/log.csv 2,3 0.08
             train --out $d/resumed --procs 2 --stop-after 20 > $d/stop.txt 2>&1 || { cat $d/stop.txt; exit 1; }
             test ! -e $d/resumed/pose.pt
             grep -q -- '--procs 2 --resume' $d/stop.txt || { echo 'the resume hint does not say --procs 2:'; cat $d/stop.txt; exit 1; }
             ! grep -q -- '--dist-url' $d/stop.txt
             train --out $d/resumed --resume > $d/resume.txt 2>&1 || { cat $d/resume.txt; exit 1; }
             grep -q 'resuming pose training at step 20 of 40' $d/resume.txt
             '${DTF_SAME_LOGS}' $d/p2/log.csv $d/resumed/log.csv 2,3 0.02
             head -5 $d/p2/log.csv | cut -d, -f1-7 > $d/p2.first; head -5 $d/resumed/log.csv | cut -d, -f1-7 > $d/resumed.first
             diff $d/p2.first $d/resumed.first")
  set_tests_properties(cli.train_pose_two_processes_follow_one_and_resume_in_one PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${DTF_DIST_ENV}")
endif()
