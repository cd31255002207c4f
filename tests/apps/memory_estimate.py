#!/usr/bin/env python3
"""The memory estimate `pfsph run` checks before its lists exist (and `pfsph info` prints) against the
peak resident memory of the run, for smoothing and cutoff ratios across what the scene format
accepts: a drop on a plate with surface tension at h/dx 1.0-6.0 and H_pf/dx 2-12, without surface
tension, and a free drop with three symmetry planes (mirror images). Each estimate must lie within
30 % of the measured peak.

usage: memory_estimate.py PFSPH PLATE_STL WORKDIR [--fit]
  --fit: also print the least-squares per-item sizes the measurements give (to set scene_memory.hpp)"""
import os
import pathlib
import re
import resource
import subprocess
import sys

pfsph, plate, work = sys.argv[1:4]
fit = "--fit" in sys.argv
work = pathlib.Path(work)
work.mkdir(parents=True, exist_ok=True)

# (name, h/dx, H_pf/dx, particles per radius, walls, surface tension, symmetry)
CASES = [
    ("default", 1.4, 4, 22, True, True, False),
    ("narrow_kernel", 1.0, 4, 22, True, True, False),
    ("wide_kernel", 2.0, 4, 16, True, True, False),
    ("wider_kernel_and_cutoff", 3.0, 6, 12, True, True, False),
    ("wide_cutoff", 1.4, 8, 16, True, True, False),
    ("cutoff_inside_support", 1.4, 2, 22, True, True, False),
    ("no_surface_tension", 1.4, 4, 24, True, False, False),
    ("kernel_wider_than_the_drop", 6.0, 12, 6, True, True, False),
    ("free_drop_mirrored", 1.4, 4, 32, False, True, True),
]


def scene(name, h, H, ppr, walls, tension, symmetry):
    wall = f"walls:\n  - name: plate\n    stl: {plate}\n    contact_angle: 90\n" if walls else ""
    mirror = ("symmetry:\n  - {axis: x, at: 0.0, fluid_side: \"+\"}\n  - {axis: y, at: 0.0, fluid_side: \"+\"}\n"
              "  - {axis: z, at: 1.3e-3, fluid_side: \"+\"}\n" if symmetry else "")
    text = (f"name: {name}\nfluids:\n  - name: water\n    preset: water_20C\n" + ("" if tension else "    surface_tension: 0\n") +
            "bodies:\n  - shape: sphere\n    fluid: water\n    diameter: 2.0e-3\n    centre: [0.0, 0.0, 1.3e-3]\n" + wall + mirror +
            f"resolution:\n  particles_per_radius: {ppr}\n  smoothing_length_ratio: {h}\n  pairwise_cutoff_ratio: {H}\n"
            "gravity: [0.0, 0.0, 0.0]\ndomain:\n  lower: [-1.6e-3, -1.6e-3, -0.6e-3]\n  upper: [1.6e-3, 1.6e-3, 2.6e-3]\n"
            f"end_time: 1.0\noutput:\n  directory: {work / name}\n  interval: 1.0\n")
    path = work / f"{name}.yaml"
    path.write_text(text)
    return path


def peak_rss_of(args):
    """Runs `args` in a child of a fresh interpreter, so that RUSAGE_CHILDREN is that one run's peak."""
    code = ("import resource, subprocess, sys\n"
            "r = subprocess.run(sys.argv[1:], capture_output=True, text=True)\n"
            "print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss, r.returncode)\n"
            "sys.stdout.write(r.stdout + r.stderr)\n")
    out = subprocess.run([sys.executable, "-c", code] + args, capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1")).stdout
    first, rest = out.split("\n", 1)
    rss_kib, code = map(int, first.split())
    return rss_kib * 1024, code, rest


rows, faults = [], []
for case in CASES:
    path = scene(*case)
    # A few steps, one snapshot after the first and a checkpoint at the end: the run's outputs included.
    rss, code, out = peak_rss_of([pfsph, "run", str(path), "--end-time", "2e-5", "--snapshot-interval", "1e-5", "-q"])
    estimate = re.search(r"memory ~(\d+) MB", out)
    info = subprocess.run([pfsph, "info", str(path)], capture_output=True, text=True).stdout
    parts = re.search(r"memory estimate: \d+ MB \((\d+) fluid rows, (\d+) of them mirror images, (\d+) wall particles, ([\d.e+]+) "
                      r"neighbour-list entries, ([\d.e+]+) fluid-wall entries, ([\d.e+]+) of them near", info)
    if code != 0 or not estimate or not parts:
        faults.append(f"{case[0]}: the run or info failed:\n{out}\n{info}")
        continue
    mb = float(estimate.group(1))
    ratio = rss / 1e6 / mb
    rows_, mirror, wall, entries, fluid_wall, near = (float(parts.group(k)) for k in range(1, 7))
    rows.append((case[0], [rows_ - mirror, mirror, wall], 4 * entries + 36 * fluid_wall + 4 * near, rss))
    print(f"{case[0]:28s} h/dx {case[1]:3.1f} H/dx {case[2]:4.1f}: estimate {mb:7.0f} MB, peak {rss / 1e6:7.0f} MB, ratio {ratio:.2f}")
    if not 1 / 1.3 <= ratio <= 1.3:
        faults.append(f"{case[0]}: peak {rss / 1e6:.0f} MB against the estimate {mb:.0f} MB (ratio {ratio:.2f}, 0.77-1.3 wanted)")
if fit and rows:
    import numpy as np
    # The entries' sizes are known (scene_memory.hpp); the rest, relative error weighted.
    a = np.array([[1.0] + r[1] for r in rows])
    b = np.array([r[3] - r[2] for r in rows])
    w = 1 / np.array([r[3] for r in rows])
    x, *_ = np.linalg.lstsq(a * w[:, None], b * w, rcond=None)
    print("fit: process %.3g B, per fluid particle %.0f B, per mirror image %.0f B, per wall particle %.0f B" % tuple(x))
if faults:
    sys.exit("\n".join(faults))
