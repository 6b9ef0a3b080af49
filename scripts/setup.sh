#!/usr/bin/env bash
# Installs the build dependencies from Debian's packages (idempotent) and builds everything into build/.
# Usage: scripts/setup.sh [--no-build] [extra cmake -D options...]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config
  libboost-dev libboost-system-dev libeigen3-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  clang libclang-rt-14-dev gnuplot-nox python3 python3-dev python3-numpy python3-scipy python3-matplotlib
  pybind11-dev python3-pytest libcairo2-dev libgif-dev clang-format clang-tidy libopenmpi-dev openmpi-bin)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build=1
if [ "${1:-}" = "--no-build" ]; then build=0; shift; fi
if ((build)); then
  jobs=$(nproc 2>/dev/null || echo 2)
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build build -j "$jobs"
  echo "setup: built into build/ (executables in build/bin/)"
fi
