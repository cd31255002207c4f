#!/usr/bin/python3
"""Figure of the contact-angle validation: measured against target angle (issue #3, validation 2).

Usage: scripts/plot_contact_angles.py [contact_angles.csv] [out.png]
The CSV is written by the validation test SessileDrop.* in its working directory (build/.../tests).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    source = sys.argv[1] if len(sys.argv) > 1 else "contact_angles.csv"
    target_png = sys.argv[2] if len(sys.argv) > 2 else source.rsplit(".", 1)[0] + ".png"
    with open(source, newline="") as f:
        rows = list(csv.DictReader(f))
    target = [float(r["target_deg"]) for r in rows]
    fit = [float(r["fit_deg"]) for r in rows]
    volume = [float(r["volume_deg"]) for r in rows]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4.2))
    ax.plot([0, 180], [0, 180], "k-", lw=1, label="Young (target)")
    ax.fill_between([0, 180], [-10, 170], [10, 190], color="0.9", label="±10° (reduced runs)")
    ax.plot(target, fit, "o", label="sphere fit")
    ax.plot(target, volume, "s", mfc="none", label="volume and base radius")
    ax.set(xlabel="target θ0 [deg]", ylabel="measured θ [deg]", xlim=(0, 180), ylim=(0, 185))
    ax.legend(loc="upper left")
    base = [float(r["base_radius_over_R0"]) for r in rows]
    eq = [float(r["target_base_radius_over_R0"]) for r in rows]
    bx.plot(target, eq, "k-", label="equilibrium cap")
    bx.plot(target, base, "o", label="measured")
    bx.set(xlabel="target θ0 [deg]", ylabel="base radius a / R0")
    bx.legend()
    fig.tight_layout()
    fig.savefig(target_png, dpi=120)
    print(f"wrote {target_png}")


if __name__ == "__main__":
    main()
