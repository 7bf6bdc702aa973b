#!/usr/bin/env bash
# Installs what is missing, builds in Release, runs the command-line steps on the bundled incisor
# scan (info, segment and prepare with its example margin), then opens the VeneerPrep window on
# the bundled scan or on the scan given as first argument. Without a display the window runs
# under xvfb-run and saves a screenshot instead: build/veneerprep-window.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"
scan="$root/data/incisor_cbct_openfulljaw_p26_fdi11.stl"
window_scan="${1:-$scan}"

"$root/scripts/setup.sh"
"$root/scripts/build.sh"

"$build/src/cli/veneerprep-cli" info "$scan"
"$build/src/cli/veneerprep-cli" segment "$scan" --margin "${scan%.stl}.margin.csv"
"$build/src/cli/veneerprep-cli" prepare "$scan" --margin "${scan%.stl}.margin.csv" \
  -o "$build/prepared_$(basename "${scan%.stl}")"
if [ -n "${DISPLAY:-}" ]; then
  exec "$build/src/ui/veneerprep" "$window_scan"
fi
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/src/ui/veneerprep" "$window_scan" --screenshot "$build/veneerprep-window.png"
echo "no display: saved the window to $build/veneerprep-window.png"
