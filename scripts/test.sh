#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install dependencies, build (Release) and run the default
# test suite (unit and physics tests; the long `validation` label is left out: ctest -L validation).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release -DPFSPH_BUILD_TESTS=ON
cmake --build --preset release -j"$(nproc)"
ctest --preset release -j"$(nproc)"
