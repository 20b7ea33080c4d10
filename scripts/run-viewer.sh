#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to the viewer on the bundled demo:
# installs dependencies, builds, and opens dtf-viewer. Without a display it renders headless and
# writes a screenshot instead (the path is printed).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install-deps.sh"
"$root/scripts/build.sh"
viewer="${DTF_BUILD_DIR:-$root/build}/app/dtf-viewer"
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$viewer" "$@"
fi
shot="${DTF_SCREENSHOT:-$root/build/demo-screenshot.png}"
echo "run-viewer: no display found; rendering the demo headless"
"$viewer" --headless --screenshot "$shot" "$@"
echo "run-viewer: screenshot written to $shot"
