#!/usr/bin/env bash
# Ctrl-C and SIGTERM through a real `dtf train classifier` of the tiny config:
# `train_interrupt.sh DTF ASSETS WORKDIR`. The first run is sent SIGINT once its first checkpoint
# is there: it must exit 130, name the step it stopped at, leave the checkpoint of that step and
# print the command that resumes it. That command (run as printed) must resume at that step; it
# is sent SIGTERM and must exit 143 with a checkpoint further on.
set -u
# Job control: without it bash starts background jobs with SIGINT ignored, and dtf keeps an
# ignored SIGINT ignored.
set -m
dtf="$1" assets="$2" work="$3"
fail() { echo "FAIL: $*"; for f in "$work"/*.txt; do echo "--- $f"; tail -n 5 "$f"; done; exit 1; }
rm -rf "$work"
mkdir -p "$work/set/scenes"
ln -s "$assets/demo/clean" "$work/set/scenes/train"
ckpt="$work/model/checkpoint/state.json"

# Waits until the checkpoint names a step above $1 (or the process ends), 120 s at most.
wait_for_step_above() {
  for _ in $(seq 1200); do
    if [ -f "$ckpt" ]; then
      step=$(sed -n 's/.*"step":\([0-9]*\).*/\1/p' "$ckpt")
      [ -n "$step" ] && [ "$step" -gt "$1" ] && return 0
    fi
    kill -0 "$pid" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}

# Waits up to 60 s for $pid to end after a signal; a run that goes on is killed and fails.
wait_for_exit() {
  for _ in $(seq 600); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  if kill -0 "$pid" 2>/dev/null; then kill -KILL "$pid"; wait "$pid"; fail "still training 60 s after $1"; fi
  wait "$pid"
}

# Far more steps than the test waits for: only a signal ends these runs.
"$dtf" train classifier --data "$work/set" --config "$assets/classifier/tiny.json" --out "$work/model" \
  --steps 1000000 --threads 1 > "$work/first_out.txt" 2> "$work/first_err.txt" &
pid=$!
wait_for_step_above 0 || fail "no checkpoint appeared"
kill -INT "$pid"
wait_for_exit SIGINT
status=$?
[ "$status" -eq 130 ] || fail "exit status $status after SIGINT, not 130"
grep -Eq "^dtf: interrupted \(Ctrl-C\) at step [0-9]+ of 1000000; checkpoint in .*/model/checkpoint; resume with:" \
  "$work/first_err.txt" || fail "no 'interrupted at step N' line"
stopped=$(sed -n 's/^dtf: interrupted (Ctrl-C) at step \([0-9]*\) of.*/\1/p' "$work/first_err.txt")
saved=$(sed -n 's/.*"step":\([0-9]*\).*/\1/p' "$ckpt")
[ "$stopped" = "$saved" ] || fail "stopped at step $stopped but the checkpoint is of step $saved"
[ ! -e "$work/model/classifier.pt" ] || fail "an interrupted run wrote a model"
resume=$(grep -A1 "resume with:" "$work/first_err.txt" | tail -n 1)
case "$resume" in *" --resume"*) ;; *) fail "the resume line has no --resume: $resume" ;; esac
echo "stopped at step $stopped; resuming with: $resume"

# exec: the background job is dtf itself, so that $! is the process the signal must reach.
eval "exec $resume" > "$work/second_out.txt" 2> "$work/second_err.txt" &
pid=$!
wait_for_step_above "$stopped" || fail "the resumed run wrote no later checkpoint"
kill -TERM "$pid"
wait_for_exit SIGTERM
status=$?
[ "$status" -eq 143 ] || fail "exit status $status after SIGTERM, not 143"
grep -q "resuming classifier training at step $stopped of 1000000" "$work/second_err.txt" ||
  fail "the printed command did not resume at step $stopped"
grep -Eq "^dtf: interrupted \(SIGTERM\) at step [0-9]+ of 1000000" "$work/second_err.txt" ||
  fail "no 'interrupted (SIGTERM)' line"
echo "ok"
