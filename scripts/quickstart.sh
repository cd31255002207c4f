#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install dependencies, build (Release), run the default
# scene (3D dam break), and print where the output went.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset release -DPFSPH_BUILD_TESTS=OFF
cmake --build --preset release -j"$(nproc)"
build/release/apps/pfsph run "$@"
