#!/usr/bin/env bash
# Regenerates docs/validation.md: every case and map of issue #7 at the campaign's resolutions, then
# the report. Runs are reused when the scene and the pfsph binary are unchanged (common.py), so a
# stopped campaign resumes. Set PFSPH to a frozen copy of the program to keep a rebuild from
# invalidating the stored runs. Cost on this 2-core machine, measured (session 16): 39 min in all,
# of which the two crown runs 15 min, the spreading 13 min, the impact cases 4 + 3.5 min and the maps
# 2.7 + 0.9 min.
set -euo pipefail
cd "$(dirname "$0")"
python=/usr/bin/python3
$python spreading.py --resolutions 10 14 20
$python impact.py --resolutions 8 10
$python impact.py --variants --resolutions 8 --weber 20 --angles 120 160
$python crown.py --resolutions 10 --films 0.2 0.4 --jobs 2 --threads 1
$python stability.py --map dt_resolution
$python stability.py --map speed_layers
$python report.py
