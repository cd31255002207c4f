#!/usr/bin/env bash
# Regenerates docs/validation.md: every case and map at the campaign's resolutions, then
# the report. Runs are reused when the scene and the pfsph binary are unchanged (common.py), so a
# stopped campaign resumes. Set PFSPH to a frozen copy of the program to keep a rebuild from
# invalidating the stored runs (and STATIC_DROPLET_SCAN to a frozen copy of the scan program). Cost on
# this 2-core machine: see docs/validation.md, "How to regenerate".
set -euo pipefail
cd "$(dirname "$0")"
python=/usr/bin/python3
$python spreading.py --resolutions 8 10 14 20
$python spreading.py --air-comparison --resolutions 6 8 --angles 30 90 150 --out ../../out/validation/spreading_air
$python impact.py --resolutions 6 8 10 12
$python impact.py --variants --resolutions 8 --weber 20 --angles 120 160
$python impact.py --air-comparison --resolutions 6 8 --weber 20 --angles 160 120 --end 1
$python crown.py --resolutions 8 10 --films 0.2 0.4 --jobs 2 --threads 1
$python crown.py --resolutions 12 --films 0.2 0.4 --jobs 1 --threads 1 --out ../../out/validation/crown_R12
$python crown.py --resolutions 16 --films 0.2 0.4 --jobs 2 --threads 1 --out ../../out/validation/crown_R16
$python crown.py --resolutions 20 --films 0.2 0.4 --jobs 1 --threads 2 --out ../../out/validation/crown_R20
$python crown.py --air-comparison --resolutions 8 --films 0.4 --end 1.5 --compare-from 1 --jobs 1 --threads 1 --out ../../out/validation/crown_air
$python static.py --case laplace
$python static.py --case contact_angles --resolutions 6 8 10 12 16
$python static.py --case contact_angles --cutoff half-radius --resolutions 16 12 10
$python stability.py --map dt_resolution
$python stability.py --map speed_layers
$python stability.py --map density_formulation
$python stability.py --map strength_cutoff
$python report.py --from-campaign ../../out/validation
