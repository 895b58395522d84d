#!/usr/bin/env bash
# Install the Debian 12 packages microimpact builds and runs with, if any is missing
# (fonts-dejavu-core: the font the figures name, so their text renders on a bare machine;
# clang-19 and flang-19: the second compiler pair that `ctest -L toolchain` cross-validates,
# flang-new-19 and clang++-19, from Debian 12's own archive).
set -euo pipefail
packages=(cmake make g++ gfortran clang-19 flang-19 pkg-config
          libgsl-dev libboost-test-dev libtomlplusplus-dev libcli11-dev libfmt-dev
          libbenchmark-dev gnuplot-nox fonts-dejavu-core python3)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
