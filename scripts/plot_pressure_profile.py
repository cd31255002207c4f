#!/usr/bin/python3
"""Radial pressure profile of a static droplet (like the seed paper's Fig. 2b).

Usage: scripts/plot_pressure_profile.py PROFILE.csv [out.png]
The CSV is written by the validation test StaticDroplet.* in its working directory. The mechanical
pressure (virial of every pair force) is the one that should step by the Laplace jump; the Tait
pressure carries the bulk offset of the pairwise cohesion (about 7 sigma/H).
"""
import sys

import matplotlib.pyplot as plt

from csv_figure import paths, read_columns, save


def main():
    source, target_png = paths(sys.argv)
    c = read_columns(source)
    r, laplace = c["r_over_R"], c["laplace_Pa"][0]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    ax.plot(r, c["mechanical_pressure_Pa"], "o-", label="mechanical (EOS + pair virial)")
    ax.plot(r, c["tait_pressure_Pa"], "s--", mfc="none", label="Tait (EOS) pressure")
    ax.step([0, 1, 1, max(r)], [laplace, laplace, 0, 0], "k-", where="post", lw=1, label="Laplace 2σ/R")
    ax.set(xlabel="r / R", ylabel="pressure [Pa]")
    ax.legend()
    save(fig, target_png)


if __name__ == "__main__":
    main()
