# The data-parallel launch of `dtf train ...` (app/cli/local_ranks.*, nets/distributed): a rank
# that dies (SIGKILL after its step 3, the hidden --debug-exit-rank-after-step) ends a `--procs 2`
# run with rc != 0 and a message naming it, well within the timeout and without a model; two
# processes started by hand with torchrun's variables (MASTER_ADDR, MASTER_PORT, WORLD_SIZE,
# RANK) train together, rank 1 writing no file at all; the flags that cannot go together fail
# naming the flag; --help shows the defaults.
if(TARGET dtf)
  set(DTF_DISTRIBUTED ${CMAKE_CURRENT_BINARY_DIR}/distributed)
  set(DTF_DISTRIBUTED_ENV "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

  foreach(killed 1 0)
    add_test(NAME cli.train_distributed_killed_rank_${killed}_ends_the_run
             COMMAND bash -c "d='${DTF_DISTRIBUTED}/killed${killed}'; rm -rf $d; mkdir -p $d/set/instances
               ln -s '${DTF_ASSETS}/demo/instances/test' $d/set/instances/train
               start=$(date +%s)
               timeout 120 '$<TARGET_FILE:dtf>' train field --data $d/set --config '${DTF_ASSETS}/field/tiny.json' --out $d/out \
                 --procs 2 --threads 1 --dist-timeout 30 --debug-exit-rank-after-step ${killed}:3 > $d/log.txt 2>&1
               rc=$?; took=$(( $(date +%s) - start )); cat $d/log.txt
               echo \"rc $rc after $took s\"
               test $rc -ne 0 && test $rc -ne 124
               grep -q 'dtf: error: rank ${killed} of 2 was killed by signal 9 (SIGKILL); stopped the other ranks' $d/log.txt
               test $took -lt 60
               test ! -e $d/out/field.pt")
    set_tests_properties(cli.train_distributed_killed_rank_${killed}_ends_the_run PROPERTIES TIMEOUT 180
                         ENVIRONMENT "${DTF_DISTRIBUTED_ENV}")
  endforeach()

  add_test(NAME cli.train_distributed_torchrun_variables
           COMMAND bash -c "set -e; d='${DTF_DISTRIBUTED}/torchrun'; rm -rf $d; mkdir -p $d/set/instances $d/rank1
             ln -s '${DTF_ASSETS}/demo/instances/test' $d/set/instances/train
             port=$(python3 -c 'import socket; s=socket.socket(); s.bind((\"127.0.0.1\", 0)); print(s.getsockname()[1])')
             for r in 0 1; do
               MASTER_ADDR=127.0.0.1 MASTER_PORT=$port WORLD_SIZE=2 RANK=$r LOCAL_RANK=$r timeout 200 \
                 '$<TARGET_FILE:dtf>' train field --data $d/set --config '${DTF_ASSETS}/field/tiny.json' --out $d/rank$r \
                 --threads 1 --dist-timeout 60 > $d/log$r.txt 2>&1 &
               pids=\"$pids $!\"
             done
             for p in $pids; do wait $p || { cat $d/log0.txt $d/log1.txt; exit 1; }; done
             grep -q 'rank 1 of 2: joining tcp://127.0.0.1:'$port $d/log1.txt
             test -e $d/rank0/field.pt
             test -z \"$(ls -A $d/rank1)\" || { echo 'rank 1 wrote:'; ls -A $d/rank1; exit 1; }")
  set_tests_properties(cli.train_distributed_torchrun_variables PROPERTIES TIMEOUT 300 ENVIRONMENT "${DTF_DISTRIBUTED_ENV}")

  if(COMMAND dtf_bad_input)
    dtf_bad_input(procs_with_rank "--procs starts its own ranks" $<TARGET_FILE:dtf> train field
                  --data ${DTF_DISTRIBUTED} --config ${DTF_ASSETS}/field/tiny.json --out ${DTF_DISTRIBUTED}/x --procs 2 --rank 1)
    dtf_bad_input(world_size_without_url "--world-size 2 needs --dist-url" $<TARGET_FILE:dtf> train field
                  --data ${DTF_DISTRIBUTED} --config ${DTF_ASSETS}/field/tiny.json --out ${DTF_DISTRIBUTED}/x --world-size 2)
    dtf_bad_input(rank_outside_world "--rank 3 is outside 0..1" $<TARGET_FILE:dtf> train detector
                  --data ${DTF_DISTRIBUTED} --config ${DTF_ASSETS}/detector/train_config_tiny.json --out ${DTF_DISTRIBUTED}/x
                  --world-size 2 --rank 3 --dist-url tcp://127.0.0.1:29999)
    dtf_bad_input(dist_url_scheme "--dist-url \"http://127.0.0.1:1\" is not tcp://HOST:PORT" $<TARGET_FILE:dtf> train pose
                  --data ${DTF_DISTRIBUTED} --config ${DTF_ASSETS}/pose/tiny.json --out ${DTF_DISTRIBUTED}/x
                  --world-size 2 --dist-url http://127.0.0.1:1)
  endif()
  # (dtf_help_defaults names its tests after the command alone, taken by other files already.)
  foreach(help_case "field|--dist-timeout FLOAT:POSITIVE=300" "detector|--procs INT:POSITIVE=1"
                    "classifier|--world-size INT:POSITIVE=1" "pose|--rank INT:NONNEGATIVE=0")
    string(REPLACE "|" ";" help_parts "${help_case}")
    list(GET help_parts 0 help_command)
    list(GET help_parts 1 help_regex)
    add_test(NAME cli.help_defaults.distributed_${help_command} COMMAND $<TARGET_FILE:dtf> train ${help_command} --help)
    set_tests_properties(cli.help_defaults.distributed_${help_command} PROPERTIES PASS_REGULAR_EXPRESSION "${help_regex}")
  endforeach()
endif()
