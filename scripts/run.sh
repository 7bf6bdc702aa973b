#!/usr/bin/env bash
# Installs what is missing, builds in Release, runs the design workflow headless on the bundled
# incisor scan with its example margin and calibration (info, segment, prepare the study's layers,
# plan the bur path in the robot frame, send it to the simulated robot, render the design) and
# lists what it wrote, then opens the VeneerPrep window on
# the bundled scan or on the scan given as first argument. Without a display the window runs
# under xvfb-run and saves a screenshot instead: build/veneerprep-window.png.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"
scan="$root/data/incisor_cbct_openfulljaw_p26_fdi11.stl"
window_scan="${1:-$scan}"

"$root/scripts/setup.sh"
# Only the two programs it runs: the tests and benchmarks are scripts/test.sh's to build.
VENEERPREP_TARGETS="veneerprep veneerprep-cli" "$root/scripts/build.sh"

cli="$build/src/cli/veneerprep-cli"
margin="${scan%.stl}.margin.csv"
out="$build/example"
mkdir -p "$out"
"$cli" info "$scan"
"$cli" segment "$scan" --margin "$margin" -o "$out/regions.ply" --margin-out "$out/margin_line.csv"
"$cli" prepare "$scan" --margin "$margin" -o "$out/preparation"
"$cli" plan "$scan" --margin "$margin" --calibration "${scan%.stl}.calibration.json" \
  -o "$out/trajectory.json"
"$cli" robot send "$out/trajectory.json" --simulate
"$cli" render "$out/regions.ply" --tooth 11 --polyline "$out/margin_line.csv" -o "$out/design.png"
echo "wrote to $out:"
ls -1 "$out"
if [ -n "${DISPLAY:-}" ]; then
  exec "$build/src/ui/veneerprep" "$window_scan"
fi
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/src/ui/veneerprep" "$window_scan" --screenshot "$build/veneerprep-window.png"
echo "no display: saved the window to $build/veneerprep-window.png"
