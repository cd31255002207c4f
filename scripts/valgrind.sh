#!/usr/bin/env bash
# A small scene under valgrind's memcheck: STL walls through CGAL, PF-SPH, snapshots and a
# checkpoint, two snapshots' worth of steps. Fails on any memcheck error or definite leak. Needs a
# Release build and the valgrind package; takes a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/valgrind}
# GOMP_SPINCOUNT set: otherwise pfsph restarts itself to set it, and the restart would leave valgrind.
GOMP_SPINCOUNT=1000 OMP_NUM_THREADS=1 valgrind --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite \
  build/release/apps/pfsph run apps/scenes/droplet_on_two_surfaces.yaml --end-time 2e-5 --snapshot-interval 1e-5 -o "$out" -q
echo "valgrind: no errors"
