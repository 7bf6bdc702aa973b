#!/usr/bin/env bash
# Installs the Debian packages VeneerPrep needs to build, test and run (only the missing ones).
set -euo pipefail

PACKAGES=(
  cmake g++ ninja-build ccache pkg-config clang-format
  qtbase5-dev libqt5opengl5-dev libgl-dev
  libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev libboost-dev
  libserialport-dev libosmesa6-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev libmeshoptimizer-dev
  nlohmann-json3-dev nettle-dev
  libopenvdb-dev  # the cut simulation benchmark's OpenVDB peer
  libopen3d-dev  # the scan registration benchmark's Open3D peer
  xvfb xauth
  poppler-utils  # pdftotext: the window tests read the PDF report's text
  dpkg-dev desktop-file-utils shared-mime-info  # the Debian package and its check
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "Installing missing packages: ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
