#!/usr/bin/env bash
# gnplab set-up: install the Debian 12 packages gnplab needs (only those missing), then
# configure and build into build/. Idempotent: rerunning only rebuilds what changed.
#
#   tools/setup.sh                 Release build in build/
#   GNPLAB_SANITIZE=ON tools/setup.sh   AddressSanitizer + UBSan build (BUILD_DIR defaults to build-asan/)
#   BUILD_DIR=dir tools/setup.sh   build somewhere else
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(
  g++ cmake make pkg-config
  libbox2d-dev libeigen3-dev libyaml-cpp-dev libpng-dev libosmesa6-dev libfreetype-dev libfontconfig-dev fonts-dejavu-core
  libgtest-dev libbenchmark-dev libfuzzylite-dev libcli11-dev nlohmann-json3-dev
  libgraphviz-dev
  python3
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
  libopenmpi-dev openmpi-bin
  chromium
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "gnplab setup: installing ${missing[*]}" >&2
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "gnplab setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    SUDO="sudo"
  fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

SANITIZE="${GNPLAB_SANITIZE:-OFF}"
if [[ "$SANITIZE" == "ON" ]]; then
  BUILD_DIR="${BUILD_DIR:-build-asan}"
  BUILD_TYPE=RelWithDebInfo
else
  BUILD_DIR="${BUILD_DIR:-build}"
  BUILD_TYPE=Release
fi

cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="$BUILD_TYPE" -DGNPLAB_SANITIZE="$SANITIZE" >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
echo "gnplab setup: built $BUILD_DIR/gnplab" >&2
