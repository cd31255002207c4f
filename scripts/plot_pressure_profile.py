#!/usr/bin/python3
"""Radial pressure profile of a static droplet (issue #3, like the seed paper's Fig. 2b).

Usage: scripts/plot_pressure_profile.py PROFILE.csv [out.png]
The CSV is written by the validation test StaticDroplet.* in its working directory. The mechanical
pressure (virial of every pair force) is the one that should step by the Laplace jump; the Tait
pressure carries the bulk offset of the pairwise cohesion (about 7 sigma/H).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    source = sys.argv[1]
    target_png = sys.argv[2] if len(sys.argv) > 2 else source.rsplit(".", 1)[0] + ".png"
    with open(source, newline="") as f:
        rows = list(csv.DictReader(f))
    r = [float(x["r_over_R"]) for x in rows]
    mech = [float(x["mechanical_pressure_Pa"]) for x in rows]
    tait = [float(x["tait_pressure_Pa"]) for x in rows]
    laplace = float(rows[0]["laplace_Pa"])
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(r, mech, "o-", label="mechanical (EOS + pair virial)")
    ax.plot(r, tait, "s--", mfc="none", label="Tait (EOS) pressure")
    ax.step([0, 1, 1, max(r)], [laplace, laplace, 0, 0], "k-", where="post", lw=1, label="Laplace 2σ/R")
    ax.set(xlabel="r / R", ylabel="pressure [Pa]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(target_png, dpi=120)
    print(f"wrote {target_png}")


if __name__ == "__main__":
    main()
