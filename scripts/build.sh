#!/usr/bin/env bash
# Configures and builds VeneerPrep in Release into build/ (or $VENEERPREP_BUILD_DIR): every
# target, or only those named in $VENEERPREP_TARGETS (space-separated, e.g. "veneerprep
# veneerprep-cli"). Extra arguments go to the CMake configure step.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"
jobs="${VENEERPREP_JOBS:-$(nproc)}"
read -r -a targets <<<"${VENEERPREP_TARGETS:-}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
if ((${#targets[@]})); then
  cmake --build "$build" -j "$jobs" --target "${targets[@]}"
else
  cmake --build "$build" -j "$jobs"
fi
