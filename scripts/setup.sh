#!/usr/bin/env bash
# Installs what hexafly needs on Debian 12 (when root; otherwise prints the exact command),
# then configures and builds it in ./build. Sourced by run.sh and test.sh; safe to re-run.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

PACKAGES=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
  libode-dev libtinyxml2-dev zlib1g-dev libboost-dev
  qtbase5-dev libqt5svg5-dev libqt5opengl5-dev libqwt-qt5-dev libopenscenegraph-dev
  xvfb xauth libgl1-mesa-dri fonts-dejavu-core parallel clang-format python3 python3-scipy
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-matplotlib
)
# What a caller needs besides (test.sh: the one-node SLURM cluster of the test `slurm`).
read -r -a extra <<< "${HEXAFLY_EXTRA_PACKAGES:-}"
PACKAGES+=("${extra[@]}")

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "hexafly setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q
    apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "hexafly setup: missing Debian packages. Run:" >&2
    echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
fi

BUILD_DIR=${HEXAFLY_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo ${HEXAFLY_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "$(nproc)"
