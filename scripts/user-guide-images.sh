#!/usr/bin/env bash
# Makes the screenshots of docs/user-guide.md (docs/images/step_*.png): builds the window and
# saves it at 1280 x 800 with each step in front, on the bundled incisor scan and its example
# margin. The Robot and Measure steps open a project made from the same scan, margin and the
# example calibration, so the calibration table is filled as after Load CAL.json. The window
# runs under xvfb-run in the C locale, so the pictures do not depend on the desktop they are
# made on.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"
images="$root/docs/images"
scan="$root/data/incisor_cbct_openfulljaw_p26_fdi11.stl"
margin="${scan%.stl}.margin.csv"
calibration="${scan%.stl}.calibration.json"

"$root/scripts/setup.sh"
VENEERPREP_TARGETS="veneerprep veneerprep-cli" "$root/scripts/build.sh"
window="$build/src/ui/veneerprep"
cli="$build/src/cli/veneerprep-cli"

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# points_of CSV [N X,Y,Z]: the margin points of an x,y,z file (its header skipped) as JSON
# arrays, point N (from 1) replaced by X,Y,Z when given.
points_of() {
  awk -F, -v n="${2:-0}" -v moved="${3:-}" 'NR > 1 && NF == 3 {
      point = (NR - 1 == n) ? moved : $1 ", " $2 ", " $3
      printf "%s[%s]", (count++ ? ", " : ""), point
    }' "$1"
}
# project OUT POINTS: a project (format in src/ui/project_file.h) on the scan by its path, with
# the margin POINTS (a JSON array), the study's layers and the example calibration's pairs.
project() {
  cat >"$1" <<JSON
{"format": "veneerprep-project", "version": 1,
 "scan": {"path": "$scan", "name": "$(basename "$scan")"},
 "tooth": {"fdi": 11},
 "margin": {"flipped": false, "points": [$2]},
 "depth": {"shownMm": 0.30},
 "layersMm": [0.15, 0.30, 0.45],
 "plan": {"burDiameterMm": 1.2, "scallopMm": 0.01, "speedMmS": 12, "margin": "shoulder"},
 "calibration": $(cat "$calibration")}
JSON
}
project "$work/calibrated.vprep" "$(points_of "$margin")"
# The same margin with its point 8 moved up onto the root, past the cervical line: the surface
# point under a pixel of the root in the labial view (veneerprep-cli pick).
root_point="$("$cli" pick "$scan" --pixel 512,330 --json | sed -E 's/.*"point":\[([^]]*)\].*/\1/')"
project "$work/margin_on_root.vprep" "$(points_of "$margin" 8 "$root_point")"

mkdir -p "$images"
# shot NAME ARGS...: the window opened with ARGS, saved as docs/images/NAME.png.
shot() {
  local name="$1"
  shift
  LC_ALL=C.UTF-8 xvfb-run -a -s "-screen 0 1280x1024x24" \
    "$window" "$@" --size 1280x800 --screenshot "$images/$name.png"
  echo "wrote docs/images/$name.png"
}
shot step_import "$scan" --step import
shot step_margin "$scan" --step margin
shot step_depth "$scan" --depth 0.3 --step depth
shot step_check "$scan" --depth 0.3 --step check
shot step_plan "$scan" --depth 0.3 --step plan --plan
shot step_margin_warning "$work/margin_on_root.vprep" --step margin
shot step_robot "$work/calibrated.vprep" --step robot --plan
# The Verify step on a scan of the tooth cut to the second layer (its designed model, 0.30 mm)
# against the last (0.45 mm): 0.15 mm left on the preparation area.
"$cli" prepare "$scan" --margin "$margin" --depth 0.3 -o "$work/cut" >/dev/null
shot step_verify "$scan" --step verify --after-scan "$work/cut_layer1.stl"
shot step_measure "$work/calibrated.vprep" --step measure
# The Measure step's tools: the crown alone, a labio-palatal section 0.5 mm mesial of the crown's
# centre, and the distance from margin point 4 (incisal) to margin point 8 (cervical).
shot step_measure_tools "$scan" --depth 0.3 --step measure --crown-only \
  --section labial-palatal,0.5 --measure-distance "$(points_of "$margin" | awk -F'[][]' '{
      split($8, a, ", "); split($16, b, ", ")
      printf "%s,%s,%s,%s,%s,%s", a[1], a[2], a[3], b[1], b[2], b[3] }')"
shot step_rendering "$scan" --view mesial --step rendering
