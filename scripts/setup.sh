#!/usr/bin/env bash
# Installs every Debian package Leeway needs to build, run, test, benchmark and fuzz. Idempotent:
# packages already present are skipped, so a second run costs a dpkg query and nothing else.
set -euo pipefail

packages=(
  build-essential cmake pkg-config   # compiler and build system
  libeigen3-dev                      # small fixed-size matrices (4-DOF mass matrix)
  libtomlplusplus-dev                # scenario files
  libcli11-dev                       # command line
  nlohmann-json3-dev                 # summary.json
  libfmt-dev                         # formatting (g++ 12 has no std::format)
  libgtest-dev libgmock-dev          # unit tests
  libbenchmark-dev                   # bench/
  gnuplot-nox                        # figures
  clang libclang-rt-14-dev           # fuzz/: clang++ 14 and its libFuzzer/ASan/UBSan runtimes
  libfftw3-dev                       # gust synthesis by inverse FFT
  libgeographiclib-dev               # latitude/longitude of the local tangent plane
  pybind11-dev python3-pybind11 python3-dev python3-numpy  # the Python module
  python3-pytest python3-pandas python3-matplotlib python3-distributed  # its tests and examples
  gpsd gpsd-clients                  # live tests: a real NMEA consumer
  valgrind                           # bench/: instruction counts (callgrind)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
