#!/usr/bin/python3
"""Figure of the contact-angle validation: measured against target angle (issue #3, validation 2).

Usage: scripts/plot_contact_angles.py [contact_angles.csv] [out.png]
The CSV is written by the validation test SessileDrop.* in its working directory (build/.../tests).
"""
import sys

import matplotlib.pyplot as plt

from csv_figure import paths, read_columns, save


def main():
    source, target_png = paths(sys.argv, "contact_angles.csv")
    c = read_columns(source)
    target = c["target_deg"]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ax.plot([0, 180], [0, 180], "k-", lw=1, label="Young (target)")
    ax.fill_between([0, 180], [-10, 170], [10, 190], color="0.9", label="±10° (reduced runs)")
    ax.plot(target, c["fit_deg"], "o", label="sphere fit")
    ax.plot(target, c["volume_deg"], "s", mfc="none", label="volume and base radius")
    ax.set(xlabel="target θ0 [deg]", ylabel="measured θ [deg]", xlim=(0, 180), ylim=(0, 185))
    ax.legend(loc="upper left")
    bx.plot(target, c["target_base_radius_over_R0"], "k-", label="equilibrium cap")
    bx.plot(target, c["base_radius_over_R0"], "o", label="measured")
    bx.set(xlabel="target θ0 [deg]", ylabel="base radius a / R0")
    bx.legend()
    save(fig, target_png)


if __name__ == "__main__":
    main()
