#!/usr/bin/env bash
# Installs what is missing, builds, checks formatting and runs every test headless.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"

"$root/scripts/setup.sh"
"$root/scripts/check-format.sh"
"$root/scripts/build.sh"

cd "$build"
if [ -z "${DISPLAY:-}" ]; then
  # GUI tests need an X server; everything else renders through OSMesa.
  # -noreset: an X server resets when its last client leaves, and a test starting in that
  # moment cannot connect.
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure -j "$(nproc)"
else
  ctest --output-on-failure -j "$(nproc)"
fi
