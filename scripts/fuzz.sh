#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang (+ASan+UBSan) into build-fuzz/ or
# $DTF_FUZZ_BUILD_DIR and runs each for N seconds (first argument, else $DTF_FUZZ_SECONDS, else
# 10), starting from the seeds in tests/fuzz/corpus/<name>/. New inputs go to BUILD/fuzz-corpus/,
# crash reproducers to BUILD/fuzz-artifacts/ (rerun one with: BUILD/tests/fuzz/dtf_fuzz_<name> FILE).
# Optional target names after the seconds restrict the run. Fails when any target finds a crash,
# a sanitizer report, an uncaught non-std exception, a hang (-timeout) or runs out of memory.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DTF_FUZZ_BUILD_DIR:-$root/build-fuzz}"
jobs="${DTF_JOBS:-$(nproc)}"
seconds="${1:-${DTF_FUZZ_SECONDS:-10}}"
shift || true
if [ $# -gt 0 ]; then
  names=("$@")
else
  names=()
  for f in "$root"/tests/fuzz/fuzz_*.cpp; do n="$(basename "$f" .cpp)"; names+=("${n#fuzz_}"); done
fi

start=$(date +%s)
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" -DDTF_SANITIZE=ON -DDTF_FUZZ=ON >/dev/null
cmake --build "$build" -j "$jobs" --target "${names[@]/#/dtf_fuzz_}"
echo "fuzz: build took $(( $(date +%s) - start )) s"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
summary=()
for name in "${names[@]}"; do
  corpus="$build/fuzz-corpus/$name" artifacts="$build/fuzz-artifacts/$name/"
  mkdir -p "$corpus" "$artifacts"
  log="$build/fuzz-$name.log"
  # OpenMesh reports every bad file on stderr; that chatter goes to the log with the crash reports.
  if "$build/tests/fuzz/dtf_fuzz_$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -print_final_stats=1 -artifact_prefix="$artifacts" \
       "$corpus" "$root/tests/fuzz/corpus/$name" >"$log" 2>&1; then
    result=ok
  else
    result=FAILED status=1
    grep -E "ERROR|SUMMARY|runtime error|Test unit written|not an InputError" "$log" | head -n 20 || true
  fi
  runs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || echo "?")
  cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -n 1 | grep -Eo '[0-9]+' || echo "?")
  summary+=("$(printf '%-12s %-6s %10s execs %6s edges  %3ss' "$name" "$result" "$runs" "$cov" "$seconds")")
done
printf 'fuzz: %s\n' "${summary[@]}"
echo "fuzz: total $(( $(date +%s) - start )) s"
exit $status
