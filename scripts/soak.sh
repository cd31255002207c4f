#!/usr/bin/env bash
# Long-run soak: the droplet-on-tube scene for 10 x its end time (40 ms simulated, about
# 10 x the demo's run time), then scripts/check_soak.py on its time series. Needs a Release build.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/soak}
build/release/apps/pfsph run apps/scenes/impact_on_tube.yaml --end-time 4.0e-2 --snapshot-interval 1.0e-3 -o "$out" -q
/usr/bin/python3 scripts/check_soak.py "$out/impact_on_tube_series.csv"
