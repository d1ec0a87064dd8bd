#!/usr/bin/env bash
# Shared set-up for ./run.sh and ./test.sh: install the Debian packages sphdrop needs (only those
# missing; apt-get update only when something must be installed), then configure and build in
# build/ (Release).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libtbb-dev libeigen3-dev libnanoflann-dev libspdlog-dev doctest-dev
          libcli11-dev nlohmann-json3-dev libtomlplusplus-dev python3-matplotlib python3-numpy
          python3-vtk9 parallel)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "sphdrop: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs"
