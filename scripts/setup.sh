#!/usr/bin/env bash
# Installs the Debian 12 packages rmpcatch needs (idempotent: only missing ones)
# and builds the project into build/ (Release). Usage: scripts/setup.sh [BUILD_DIR] [cmake args...]
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(cmake g++ make pkg-config libmujoco-dev libqhull-dev libosmesa6-dev libeigen3-dev libyaml-cpp-dev
          libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev ffmpeg
          python3-matplotlib python3-numpy pybind11-dev python3-pybind11 python3-pytest
          libjs-three chromium)   # the HTML report's 3D replay (three.js) and its browser test
PACKAGES+=(libegl-dev libegl-mesa0 libgl1-mesa-dri)  # render.backend: egl (surfaceless EGL; llvmpipe without a GPU)
PACKAGES+=(slurm-wlm munge)       # the Slurm test's private cluster (scripts/slurm/, docs/CAMPAIGNS.md)
PACKAGES+=(python3-torch)         # examples/python/train_ppo.py: the learned pilot's training (CPU; docs/PILOTS.md "learned")

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

BUILD_DIR="${1:-build}"
shift || true
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
