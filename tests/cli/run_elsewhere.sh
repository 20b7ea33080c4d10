#!/usr/bin/env bash
# `run_elsewhere.sh COMMAND [ARGS...]`: runs the command in a fresh, empty working folder outside
# the source and build trees (removed afterwards) and exits with its status: what a user who runs
# the program from a folder of their own sees.
set -u
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cd "$dir"
"$@"
