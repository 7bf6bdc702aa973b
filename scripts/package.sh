#!/usr/bin/env bash
# Installs what is missing, builds the two programs in Release into build/ (or
# $VENEERPREP_BUILD_DIR) and packs them, the sample data and the desktop files into a Debian
# package there: build/veneerprep_<version>_<arch>.deb. Install it with
# `apt install ./build/veneerprep_*.deb`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${VENEERPREP_BUILD_DIR:-$root/build}"

"$root/scripts/setup.sh"
VENEERPREP_TARGETS="veneerprep veneerprep-cli" "$root/scripts/build.sh"
cd "$build"
cpack -G DEB
ls -1 "$build"/veneerprep_*.deb
