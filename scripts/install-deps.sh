#!/usr/bin/env bash
# Installs pfsph's build and test dependencies from Debian's packages (Debian 12).
# Idempotent: when every package is present it only checks and returns within a second or two.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libeigen3-dev            # dense vectors for particle data
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev   # STL import and repair (libwall)
  libhdf5-dev              # snapshot output
  libgtest-dev             # unit and validation tests
  libbenchmark-dev         # speed benchmarks
  libcli11-dev             # command line of the pfsph program
  libfmt-dev               # formatted progress and error messages
  libyaml-cpp-dev          # scene files
  clang libclang-rt-dev libomp-dev   # libFuzzer harnesses (scripts/fuzz.sh)
  valgrind                 # scripts/valgrind.sh
  python3 python3-numpy python3-matplotlib python3-h5py   # plots of validation output
  python3-scipy            # reference solutions (scripts/validation/capillary_wave.py)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
