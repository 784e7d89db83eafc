#!/usr/bin/env bash
# Set-up for a fresh Debian 12 machine (run as root, or with the packages
# already installed):
#   bash bootstrap.sh run    install what is missing, build, run the default scenario
#   bash bootstrap.sh test   install what is missing, build, run the whole test suite
# Idempotent: installs only missing packages and says which.
set -euo pipefail
cd "$(dirname "$0")"

mode="${1:-run}"
case "$mode" in run|test|deps|build) ;; *) echo "usage: bash bootstrap.sh run|test|deps|build" >&2; exit 2 ;; esac

packages=(
  build-essential cmake pkg-config
  libmujoco-dev libosmesa6-dev
  libopencv-dev libopencv-contrib-dev
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libnlopt-cxx-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  slurm-wlm munge
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap: installing missing packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "bootstrap: need root to install them (or install them yourself): apt-get install ${missing[*]}" >&2
    exit 2
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "bootstrap: all ${#packages[@]} packages present"
fi
[ "$mode" = deps ] && exit 0

jobs="$(nproc)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
[ "$mode" = build ] && exit 0

if [ "$mode" = test ]; then
  ctest --preset release -j "$jobs"
else
  # Software rendering (OSMesa) needs no display or GPU.
  ./build/bin/uavtb run
fi
