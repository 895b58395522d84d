#!/usr/bin/env bash
# Install the Debian 12 packages microimpact builds and runs with, if any is missing
# (fonts-dejavu-core: the font the figures name, so their text renders on a bare machine;
# python3-dev, pybind11-dev: the Python module; python3-numpy: what it returns; python3-pytest:
# its tests; python3-matplotlib, python3-pandas: what the example draws with and what
# Case.sweep(as_frame=True) gives, so that no test of the module is skipped).
set -euo pipefail
packages=(cmake make g++ gfortran pkg-config
          libgsl-dev libboost-test-dev libtomlplusplus-dev libcli11-dev libfmt-dev
          libbenchmark-dev gnuplot-nox fonts-dejavu-core python3
          python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
          python3-matplotlib python3-pandas)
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
