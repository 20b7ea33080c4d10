#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a passing test suite: installs dependencies,
# builds (Release), and runs every fast test through ctest. Long tests carry the label "long":
# run them with DTF_TEST_LABELS=long.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
build="${DTF_BUILD_DIR:-$root/build}"
if [ -n "${DTF_TEST_LABELS:-}" ]; then
  ctest --test-dir "$build" --output-on-failure -L "$DTF_TEST_LABELS"
else
  ctest --test-dir "$build" --output-on-failure -LE long -j "$(nproc)"
fi
