#!/usr/bin/env bash
# Installs what is missing, builds in Release and runs VeneerPrep on the bundled incisor scan.
# Until the window exists this runs `veneerprep-cli info` on the bundled scan.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"
scan="$root/data/incisor_cbct_openfulljaw_p26_fdi11.stl"

"$root/scripts/setup.sh"
"$root/scripts/build.sh"

"$build/src/cli/veneerprep-cli" info "$scan"
"$build/src/cli/veneerprep-cli" segment "$scan" --margin "${scan%.stl}.margin.csv"
"$build/src/cli/veneerprep-cli" prepare "$scan" --margin "${scan%.stl}.margin.csv" \
  -o "$build/prepared_$(basename "${scan%.stl}")"
