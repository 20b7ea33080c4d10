#!/usr/bin/env bash
# Installs every Debian 12 package listed in scripts/debian-packages.txt (apt-get only) and the
# npm glTF validator used by the tests. Idempotent: a second run installs nothing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"

mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$here/debian-packages.txt")
if ! command -v node >/dev/null 2>&1; then wanted+=(nodejs); fi
if ! command -v npm >/dev/null 2>&1; then wanted+=(npm); fi

missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${#missing[@]} Debian packages: ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all ${#wanted[@]} Debian packages present"
fi

# The Khronos glTF validator is a JavaScript library; tests/tools/validate_gltf.js calls it.
tools="$root/tests/tools"
if [ ! -d "$tools/node_modules/gltf-validator" ]; then
  echo "install-deps: installing gltf-validator from npm into tests/tools"
  (cd "$tools" && npm install --no-audit --no-fund --silent)
fi
