#!/usr/bin/env bash
# Configures and builds the project (Release by default) into build/ or $DTF_BUILD_DIR.
# Usage: scripts/build.sh [cmake preset args...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DTF_BUILD_DIR:-$root/build}"
jobs="${DTF_JOBS:-$(nproc)}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${DTF_BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build" -j "$jobs"
