#!/usr/bin/python3
"""Figure of the contact-angle validation (validation 2; paper Fig. 3): measured against
target angle, base radius against the equilibrium cap, and the drops themselves.

Usage: scripts/plot_contact_angles.py [TABLE.csv ...] [out.png]
The CSVs are written by the validation test SessileDrop.* in its working directory (build/.../tests):
contact_angles_R<n>.csv with one row per drop (contact_angles_R16_<θ0>.csv, one per full-resolution
test: give them all, their rows are drawn together), and the particles of each drop in the file named
in its profile_csv column (radial distance and height over R0, interface flag). Without arguments:
contact_angles_R16_*.csv in the working directory.
"""
import csv
import glob
import math
import os
import re
import sys

import matplotlib.pyplot as plt

from csv_figure import save


def read_rows(source):
    with open(source, newline="") as f:
        return list(csv.DictReader(f))


def equilibrium_cap(theta):
    """Sphere radius and centre height over R0 of the equilibrium cap (volume of the unit sphere)."""
    c = math.cos(theta)
    radius = (4 / (2 - 3 * c + c**3)) ** (1 / 3)
    return radius, -radius * c


def draw_drop(ax, row, directory):
    target = float(row["target_deg"])
    profile = os.path.join(directory, row["profile_csv"])
    if os.path.exists(profile):
        particles = read_rows(profile)
        bulk = [p for p in particles if p["interface"] == "0"]
        surface = [p for p in particles if p["interface"] == "1"]
        for group, colour in ((bulk, "0.75"), (surface, "tab:blue")):
            ax.plot([float(p["radial_over_R0"]) for p in group], [float(p["height_over_R0"]) for p in group], ".",
                    color=colour, ms=2)
    arc = [math.pi * k / 200 for k in range(201)]

    def circle(radius, centre, **style):
        points = [(radius * math.sin(a), centre + radius * math.cos(a)) for a in arc]
        points = [p for p in points if p[1] >= 0]
        ax.plot([p[0] for p in points], [p[1] for p in points], **style)

    radius, centre = equilibrium_cap(math.radians(target))
    circle(radius, centre, color="k", lw=1, label="equilibrium cap")
    circle(float(row["fit_radius_over_R0"]), float(row["fit_centre_height_over_R0"]), color="tab:red", lw=1,
           ls="--", label="sphere fit")
    ax.axhline(0, color="k", lw=0.8)
    ax.set_aspect("equal")
    ax.set_title(f"θ0 = {target:.0f}°: fit {float(row['fit_deg']):.1f}°", fontsize=9)
    ax.set(xlim=(0, 2.5), ylim=(-0.05, 2.05), xlabel="r / R0")


def main():
    sources = [a for a in sys.argv[1:] if not a.endswith(".png")] or sorted(glob.glob("contact_angles_R16_*.csv"))
    if not sources:
        raise SystemExit(f"usage: {sys.argv[0]} TABLE.csv [TABLE.csv ...] [out.png] (no contact_angles_R16_*.csv here)")
    pngs = [a for a in sys.argv[1:] if a.endswith(".png")]
    target_png = pngs[0] if pngs else re.sub(r"_\d+$", "", sources[0].rsplit(".", 1)[0]) + ".png"
    rows = sorted((row for source in sources for row in read_rows(source)), key=lambda r: float(r["target_deg"]))
    directory = os.path.dirname(sources[0])
    target = [float(r["target_deg"]) for r in rows]
    fig = plt.figure(figsize=(13, 7))
    columns = max(2, len(rows))  # two panels on top, one drop per column below
    grid = fig.add_gridspec(2, columns)
    ax = fig.add_subplot(grid[0, : columns // 2])
    bx = fig.add_subplot(grid[0, columns // 2:])
    ax.plot([0, 180], [0, 180], "k-", lw=1, label="Young (target)")
    ax.fill_between([0, 180], [-10, 170], [10, 190], color="0.9", label="±10° (reduced runs)")
    ax.plot(target, [float(r["fit_deg"]) for r in rows], "o", label="sphere fit")
    ax.plot(target, [float(r["volume_deg"]) for r in rows], "s", mfc="none", label="volume and base radius")
    ax.set(xlabel="target θ0 [deg]", ylabel="measured θ [deg]", xlim=(0, 180), ylim=(0, 185))
    ax.legend(loc="upper left", fontsize=8)
    bx.plot(target, [float(r["target_base_radius_over_R0"]) for r in rows], "k-", label="equilibrium cap")
    bx.plot(target, [float(r["base_radius_over_R0"]) for r in rows], "o", label="first-layer footprint")
    if "fitted_base_radius_over_R0" in rows[0]:
        bx.plot(target, [float(r["fitted_base_radius_over_R0"]) for r in rows], "^", mfc="none", label="fitted sphere")
    if "equimolar_base_radius_over_R0" in rows[0]:
        bx.plot(target, [float(r["equimolar_base_radius_over_R0"]) for r in rows], "s", mfc="none",
                label="equimolar cap")
    bx.set(xlabel="target θ0 [deg]", ylabel="base radius a / R0")
    bx.legend(fontsize=8)
    if "profile_csv" in rows[0]:
        for k, row in enumerate(rows):
            draw_drop(fig.add_subplot(grid[1, k]), row, directory)
        fig.axes[-1].legend(fontsize=7, loc="upper right")
    save(fig, target_png)


if __name__ == "__main__":
    main()
