#!/usr/bin/env bash
# Idempotent set-up on Debian 12: install the Debian packages slamnav needs
# (only those missing), then configure and build (Release) into ./build.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake pkg-config zlib1g-dev libsuitesparse-dev
  libmrpt-dev mrpt-apps mrpt-common
  libeigen3-dev libpcl-dev libopencv-dev libwxgtk3.2-dev
  libgtest-dev libbenchmark-dev libceres-dev)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi

JOBS=$(nproc)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$JOBS"
