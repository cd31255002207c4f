#!/usr/bin/python3
"""Figure of a run's CSV time series (NAME_series.csv, written by `pfsph run SCENE.yaml`).

Usage: scripts/plot_series.py SERIES.csv [out.png]
Panels: kinetic energy and max speed over time; per wall surface the spreading ratio D/D0 (contact
radius from the wetted area) and the mean normal stress. The provenance lines head the figure.
"""
import sys

import one_line_errors

one_line_errors.install("plot")

import matplotlib.pyplot as plt  # noqa: E402

from csv_figure import paths, save  # noqa: E402
from series_csv import read_series  # noqa: E402


def main():
    source, target_png = paths(sys.argv)
    try:
        provenance, c = read_series(source)
    except (OSError, UnicodeDecodeError, ValueError, KeyError) as e:
        raise ValueError(f"{source}: not a readable pfsph time series ({e})") from None
    t_ms = [1e3 * t for t in c["time_s"]]
    # Wall surfaces are the prefixes with a spreading ratio; free bodies, deformable bodies and the
    # droplet have columns of their own ("body NAME:", "deformable NAME:", "droplet:").
    surfaces = sorted({name.rsplit(":", 1)[0] for name in c if name.endswith(":spreading_ratio")})
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    axes[0][0].plot(t_ms, c["kinetic_energy_J"], label="kinetic")
    if "surface_energy_change_J" in c:  # series written before this column have none
        axes[0][0].plot(t_ms, c["surface_energy_change_J"], label="surface (change since the start)")
        axes[0][0].legend(fontsize=8)
    axes[0][0].set(xlabel="t [ms]", ylabel="energy [J]")
    axes[0][1].plot(t_ms, c["max_speed_m_s"])
    axes[0][1].set(xlabel="t [ms]", ylabel="max |u| [m/s]")
    for s in surfaces:
        axes[1][0].plot(t_ms, c[f"{s}:spreading_ratio"], label=s)
        axes[1][1].plot(t_ms, c[f"{s}:mean_normal_stress_Pa"], label=s)
    axes[1][0].set(xlabel="t [ms]", ylabel="spreading ratio D/D0")
    axes[1][1].set(xlabel="t [ms]", ylabel="mean normal stress [Pa]")
    for ax in axes[1]:
        if surfaces:
            ax.legend(fontsize=8)
    fig.suptitle("\n".join(p[:110] for p in provenance[:2]), fontsize=8)
    save(fig, target_png)


if __name__ == "__main__":
    main()
