#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run of the core tests (and, with DTF_ASAN_RENDER=1,
# the render tests): gcc, -DDTF_SANITIZE=ON, -O1 -g1 (line tables for the reports, quick to build),
# into build-asan/ or $DTF_ASAN_BUILD_DIR. Builds only the test programs named, never the libtorch
# targets. Runs the default (non-Long) tests in two gtest shards side by side; any sanitizer report
# aborts its shard and fails the script. Assumes scripts/install-deps.sh has run.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DTF_ASAN_BUILD_DIR:-$root/build-asan}"
jobs="${DTF_JOBS:-$(nproc)}"
targets=(dtf_core_tests)
[ "${DTF_ASAN_RENDER:-0}" = 1 ] && targets+=(dtf_render_tests)

start=$(date +%s)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DDTF_SANITIZE=ON >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
echo "asan-tests: build took $(( $(date +%s) - start )) s"

export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
shards="${DTF_ASAN_SHARDS:-2}"
status=0
for target in "${targets[@]}"; do
  exe="$build/tests/$target"
  t0=$(date +%s)
  pids=()
  for ((i = 0; i < shards; ++i)); do
    GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i "$exe" --gtest_filter='-Long*' --gtest_brief=1 \
      >"$build/$target.shard$i.log" 2>&1 &
    pids+=($!)
  done
  for ((i = 0; i < shards; ++i)); do
    if ! wait "${pids[$i]}"; then
      status=1
      echo "asan-tests: $target shard $i FAILED:"
      tail -n 80 "$build/$target.shard$i.log"
    fi
  done
  passed=$(cat "$build/$target".shard*.log | grep -Eo '\[  PASSED  \] [0-9]+' | awk '{n += $NF} END {print n + 0}')
  echo "asan-tests: $target: $passed tests passed under ASan+UBSan in $(( $(date +%s) - t0 )) s"
done
echo "asan-tests: total $(( $(date +%s) - start )) s"
exit $status
