#!/usr/bin/env bash
# Usage: run_as_unprivileged.sh BINARY [ARGS...]
# Runs a test binary as the unprivileged user nobody when the suite runs as root (permission bits do
# not stop root, so the read-only-folder tests skip themselves as root). A clone in a private 0700
# folder (what mktemp -d and root's home directory are) hides the binary from nobody, so the binary
# is copied to a folder nobody can reach first; the tests it runs make their own temporary folders.
set -euo pipefail
binary="$(realpath "$1")"
shift
if [ "$(id -u)" != 0 ]; then exec "$binary" "$@"; fi
if ! command -v runuser >/dev/null; then
  echo "run_as_unprivileged: runuser not found; running as root, where these tests skip themselves"
  exec "$binary" "$@"
fi
run_dir="/"
if ! runuser -u nobody -- test -x "$binary"; then
  run_dir="$(mktemp -d)"
  trap 'rm -rf "$run_dir"' EXIT
  cp "$binary" "$run_dir/"
  chmod 755 "$run_dir" "$run_dir/$(basename "$binary")"
  binary="$run_dir/$(basename "$binary")"
fi
cd "$run_dir"
status=0
runuser -u nobody -- "$binary" "$@" || status=$?
exit "$status"
