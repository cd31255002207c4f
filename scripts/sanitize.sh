#!/usr/bin/env bash
# Debug build with AddressSanitizer and UndefinedBehaviorSanitizer; runs the unit tests under them,
# then the physics tests that fit the CI's time budget there (preset asan-physics: the 29 of 42
# that take under about 16 s in release; the sanitizers cost 8-15 x).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --preset asan
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)"
ctest --preset asan-physics -j"$(nproc)"
