#!/usr/bin/env bash
# A bad-input check of a real program: `expect_error.sh REGEX COMMAND [ARGS...]` passes when the
# command exits with a non-zero status below 128 (1 for bad input, CLI11's own codes for bad
# options; not 0, and not a signal such as a segfault or an abort, 128 + N) and
# its output matches REGEX (extended grep, case-sensitive). Prints what it saw either way.
set -u
regex="$1"
shift
output="$("$@" 2>&1)"
status=$?
printf '%s\n' "$output" | tail -n 5
echo "exit status: $status"
if [ "$status" -eq 0 ]; then echo "FAIL: exited 0 on bad input"; exit 1; fi
if [ "$status" -ge 128 ]; then echo "FAIL: status $status (a crash or a signal, not a clear error)"; exit 1; fi
if printf '%s\n' "$output" | grep -q "terminate called"; then echo "FAIL: uncaught exception"; exit 1; fi
if ! printf '%s\n' "$output" | grep -Eq -- "$regex"; then echo "FAIL: no line matches: $regex"; exit 1; fi
echo "ok"
