# `dtf train detector --frames stream` reads each batch from disk and trains exactly what
# --frames memory trains: the same loss log (all but the speed column) and the same weights
# (compared through the detector each writes: with its score threshold lowered so that it reports
# dozens of peaks, its scores, codes and masks on a frame are identical).
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_STREAM ${CMAKE_CURRENT_BINARY_DIR}/train-stream)
  add_test(NAME cli.train_detector_streamed_equals_in_memory
           COMMAND bash -c "set -e; rm -rf '${DTF_STREAM}'; mkdir -p '${DTF_STREAM}/set/scenes'; ln -s '${DTF_ASSETS}/demo/clean' '${DTF_STREAM}/set/scenes/train'
             for m in memory stream; do
               '$<TARGET_FILE:dtf>' train detector --data '${DTF_STREAM}/set' --config '${DTF_ASSETS}/detector/train_config_tiny.json' --out '${DTF_STREAM}/'$m --frames $m --threads 1 > '${DTF_STREAM}/'$m.txt
               cut -d, -f1-6 '${DTF_STREAM}/'$m/training_log.csv > '${DTF_STREAM}/'$m.losses
               sed -i 's/\"scoreThreshold\": [0-9.e+-]*/\"scoreThreshold\": 0.01/' '${DTF_STREAM}/'$m/detector_config.json
               mkdir '${DTF_STREAM}/'$m-det
               '$<TARGET_FILE:dtf>' detect --no-pose --frame '${DTF_ASSETS}/demo/clean/0001' --detector '${DTF_STREAM}/'$m --out '${DTF_STREAM}/'$m-det/r.json --threads 1 > /dev/null
               sed '/\"timing_ms\"/,/}/d; /\"model\"/d' '${DTF_STREAM}/'$m-det/r.json > '${DTF_STREAM}/'$m.detections
             done
             grep -q 'streamed from disk' '${DTF_STREAM}/stream.txt'
             grep -q '\"frames_streamed\": true' '${DTF_STREAM}/stream/training.json'
             grep -q '\"frames_streamed\": false' '${DTF_STREAM}/memory/training.json'
             test $(wc -l < '${DTF_STREAM}/memory.losses') -eq 7
             diff '${DTF_STREAM}/memory.losses' '${DTF_STREAM}/stream.losses'
             test $(grep -c '\"score\"' '${DTF_STREAM}/memory.detections') -gt 10
             diff '${DTF_STREAM}/memory.detections' '${DTF_STREAM}/stream.detections'
             cmp '${DTF_STREAM}/memory-det/r_mask_0.png' '${DTF_STREAM}/stream-det/r_mask_0.png'")
  set_tests_properties(cli.train_detector_streamed_equals_in_memory PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  dtf_help_defaults("train detector|--frames TEXT:.auto,memory,stream.=auto"
                    "train pose|--scene-samples TEXT:.auto,memory,stream.=auto")

  # `dtf train pose --scene-samples stream` keeps an index of the objects and reads each batch's
  # clouds from their frames: the same loss log as the clouds held in memory (all but the time column).
  set(DTF_STREAM_POSE ${CMAKE_CURRENT_BINARY_DIR}/train-stream-pose)
  add_test(NAME cli.train_pose_streamed_equals_in_memory
           COMMAND bash -c "set -e; rm -rf '${DTF_STREAM_POSE}'; mkdir -p '${DTF_STREAM_POSE}/set/scenes' '${DTF_STREAM_POSE}/set/instances'
             ln -s '${DTF_ASSETS}/demo/clean' '${DTF_STREAM_POSE}/set/scenes/train'; ln -s '${DTF_ASSETS}/demo/instances/test' '${DTF_STREAM_POSE}/set/instances/train'
             for m in memory stream; do
               '$<TARGET_FILE:dtf>' train pose --data '${DTF_STREAM_POSE}/set' --config '${DTF_ASSETS}/pose/tiny.json' --field '${DTF_ASSETS}/field/model' --out '${DTF_STREAM_POSE}/'$m --scene-samples $m --threads 1 > '${DTF_STREAM_POSE}/'$m.txt
               cut -d, -f1-8 '${DTF_STREAM_POSE}/'$m/log.csv > '${DTF_STREAM_POSE}/'$m.losses
             done
             grep -q 'streamed from disk' '${DTF_STREAM_POSE}/stream.txt'
             grep -q '\"scene_samples_streamed\": true' '${DTF_STREAM_POSE}/stream/pose_manifest.json'
             test $(wc -l < '${DTF_STREAM_POSE}/memory.losses') -ge 5
             diff '${DTF_STREAM_POSE}/memory.losses' '${DTF_STREAM_POSE}/stream.losses'")
  set_tests_properties(cli.train_pose_streamed_equals_in_memory PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  dtf_bad_input(train_detector_frames_holding "--frames: disk not in" $<TARGET_FILE:dtf> train detector
                --data ${DTF_STREAM}/set --config ${DTF_ASSETS}/detector/train_config_tiny.json --out ${DTF_STREAM}/never
                --frames disk --threads 1)
endif()

# `dtf train classifier --scene-samples stream`: the same loss log as in memory (all but the time).
if(TARGET dtf AND TARGET dtf-viewer)
  set(DTF_STREAM_CLS ${CMAKE_CURRENT_BINARY_DIR}/train-stream-classifier)
  add_test(NAME cli.train_classifier_streamed_equals_in_memory
           COMMAND bash -c "set -e; rm -rf '${DTF_STREAM_CLS}'; mkdir -p '${DTF_STREAM_CLS}/set/scenes'; ln -s '${PROJECT_SOURCE_DIR}/assets/demo/clean' '${DTF_STREAM_CLS}/set/scenes/train'
             for m in memory stream; do
               '$<TARGET_FILE:dtf>' train classifier --data '${DTF_STREAM_CLS}/set' --config '${PROJECT_SOURCE_DIR}/assets/classifier/tiny.json' --out '${DTF_STREAM_CLS}/'$m --scene-samples $m --steps 10 --threads 1 > '${DTF_STREAM_CLS}/'$m.txt
               cut -d, -f1-4 '${DTF_STREAM_CLS}/'$m/log.csv > '${DTF_STREAM_CLS}/'$m.losses
             done
             grep -q 'streamed from disk' '${DTF_STREAM_CLS}/stream.txt'
             test $(wc -l < '${DTF_STREAM_CLS}/memory.losses') -eq 3
             diff '${DTF_STREAM_CLS}/memory.losses' '${DTF_STREAM_CLS}/stream.losses'")
  set_tests_properties(cli.train_classifier_streamed_equals_in_memory PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")
  dtf_help_defaults("train classifier|--scene-samples TEXT:.auto,memory,stream.=auto")
endif()
