#!/usr/bin/python3
"""Validation case 2: low-We impact of a water drop on a hydrophobic dry wall (seed §4.3, after Kim et
al., Langmuir 28 (2012) 11250; the Pasandideh-Fard et al. 1996 and Laan et al. 2014 correlations).

A D0 = 2 mm water drop falls at U onto a flat plate of contact angle theta0 (120 and 160 deg), as a
quarter by symmetry, gravity on, no air unless --air. U is set from We = rho U^2 D0 / sigma.
Measured (from the run's time series):
- beta(t) = D(t)/D0 with D the wetted diameter (fluid particles within dx of the wall, as a disc:
  the series' spreading_ratio), and beta_lat(t) from the drop's maximum lateral diameter
  (droplet:lateral_diameter_m);
- beta_max of each, and the band of the Pasandideh-Fard et al. (1996) and Laan et al. (2014)
  correlations with theta_a = theta0, widened by 15 % (the criterion); at 160 deg also
  Clanet et al.'s (2004) 0.9 We^(1/4);
- rebound: the first time after the maximum spread at which the wetted area is back to at most 4 dx^2,
  a few stray particles (one particle off the mirror planes counts four times in the quarter).

Usage: scripts/validation/impact.py [--resolutions 10] [--weber 10 20 40] [--angles 120 160] [--air] [--full]
       scripts/validation/impact.py --variants --resolutions 8 --weber 20 --angles 120 160
       scripts/validation/impact.py --air-comparison --resolutions 6 --weber 20 --angles 160 120 --end 1
Writes DIR/impact_fits.csv, DIR/beta_t_R<n>.csv, DIR/impact_beta_max.png and DIR/impact_beta_t.png.
"""
import argparse
import math
import os
import sys

import matplotlib.pyplot as plt

from common import (AIR_MODELS, ROOT, WATER, capillary_time, impact_speed, in_air, read_series, run_all, speed_accuracy_chart,
                    write_rows)
from csv_figure import save

DIAMETER = 2.0e-3
WETTED = "plate/box:spreading_ratio"
LATERAL = "droplet:lateral_diameter_m"


def correlations(weber, theta_deg, liquid=WATER):
    """beta_max of Pasandideh-Fard et al. (1996), Laan et al. (2014) and Clanet et al. (2004)."""
    U = impact_speed(weber, DIAMETER, liquid)
    re = liquid["density"] * U * DIAMETER / liquid["viscosity"]
    pasandideh = math.sqrt((weber + 12) / (3 * (1 - math.cos(math.radians(theta_deg))) + 4 * weber / math.sqrt(re)))
    p = weber * re ** (-0.4)
    laan = re**0.2 * math.sqrt(p) / (1.24 + math.sqrt(p))
    clanet = 0.9 * weber**0.25
    return pasandideh, laan, clanet, re


def scene(weber, theta, per_radius, end_time, air, full=False):
    """The quarter drop (symmetry planes x = 0 and y = 0), or with `full` the whole drop on the whole
    plate (what the quarter saves: "model no more than a scene needs")."""
    R = 0.5 * DIAMETER
    dx = R / per_radius
    U = impact_speed(weber, DIAMETER)
    span = 2.6 * R  # beta_max stays below 2.6 at these We (the correlations give 1.6-2.6)
    depth = max(0.6e-3, 6 * dx)
    s = {
        "name": "impact",
        "fluids": [{"name": "water", "preset": "water_20C"}],
        # One lattice step of air between the drop and the wall at t = 0.
        "bodies": [{"shape": "sphere", "fluid": "water", "diameter": DIAMETER, "centre": [0.0, 0.0, R + 1.5 * dx],
                    "velocity": [0.0, 0.0, -U]}],
        "walls": [{"name": "plate", "box": {"lower": [-0.6 * R, -0.6 * R, -depth], "upper": [span, span, 0.0]},
                   "contact_angle": theta}],
        "symmetry": [{"axis": "x", "at": 0.0, "fluid_side": "+"}, {"axis": "y", "at": 0.0, "fluid_side": "+"}],
        "resolution": {"particles_per_radius": per_radius},
        "gravity": [0.0, 0.0, -9.81],
        "end_time": end_time,
        "output": {"directory": "", "interval": end_time / 8, "series_interval": end_time / 400},
        "domain": {"lower": [0.0, 0.0, -depth], "upper": [span, span, 4.0 * R]},
    }
    if air:
        in_air(s, span, dx, overhang=0.5 * R)
    if full:
        del s["symmetry"]
        s["walls"][0]["box"]["lower"] = [-span, -span, -depth]
        s["domain"]["lower"] = [-span, -span, -depth]
    return s


def analyse(record, weber, theta, per_radius, air):
    series = read_series(record["series"])
    t, beta = series["time_s"], series[WETTED]
    lateral = [d / DIAMETER for d in series[LATERAL]]
    k_max = max(range(len(beta)), key=lambda k: beta[k])
    touched = next((k for k, b in enumerate(beta) if b > 0), None)
    # beta of a wetted area of 4 dx^2: 2 sqrt(4 dx^2 / pi) / D0 with dx = D0 / (2 R/dx). A particle or
    # two left on the plate is not the drop (the whole drop at 160 deg leaves one behind).
    stray = 2 / (math.sqrt(math.pi) * per_radius)
    rebound = next((t[k] for k in range(k_max, len(beta)) if beta[k] <= stray), math.nan)
    pasandideh, laan, clanet, re = correlations(weber, theta)
    lo, hi = 0.85 * min(pasandideh, laan), 1.15 * max(pasandideh, laan)
    t_touch = t[touched] if touched is not None else math.nan
    fit = {"weber": weber, "theta_deg": theta, "particles_per_radius": per_radius, "air": int(air),
           "reynolds": round(re, 1), "beta_max_wetted": round(beta[k_max], 4), "t_beta_max_ms": round(1e3 * (t[k_max] - t_touch), 4),
           "beta_max_lateral": round(max(lateral), 4), "pasandideh_fard": round(pasandideh, 4), "laan": round(laan, 4),
           "clanet": round(clanet, 4), "band_low": round(lo, 4), "band_high": round(hi, 4),
           "in_band": int(lo <= beta[k_max] <= hi),
           "rebound_ms": round(1e3 * (rebound - t_touch), 4) if math.isfinite(rebound) else "none",
           "fluid_particles": int(series["fluid_particles"][0]), "wall_particles": int(series["wall_particles"][0]),
           "wall_seconds": round(record["wall_seconds"], 1), "threads": record["threads"]}
    history = [{"weber": weber, "theta_deg": theta, "t_ms": round(1e3 * (a - t_touch), 5), "beta_wetted": round(b, 5),
                "beta_lateral": round(c, 5)} for a, b, c in zip(t, beta, lateral)]
    return fit, history


VARIANTS = {  # name: what it changes in the scene (the speed-for-accuracy trades)
    "quarter (base)": lambda s: s,
    "full domain": None,  # built by scene(full=True)
    "Δt factor 0.5": lambda s: s["resolution"].update(time_step_factor=0.5) or s,
    "Δt factor 2": lambda s: s["resolution"].update(time_step_factor=2.0) or s,
    "H_pf = 3.5 dx": lambda s: s["resolution"].update(pairwise_cutoff_ratio=3.5) or s,
    "H_pf = 5 dx": lambda s: s["resolution"].update(pairwise_cutoff_ratio=5.0) or s,
    "h = 1.7 dx": lambda s: s["resolution"].update(smoothing_length_ratio=1.7) or s,  # the kernel's support 2h
    "h = 2 dx": lambda s: s["resolution"].update(smoothing_length_ratio=2.0) or s,
}


def variants(args, end_time):
    """Each variant of VARIANTS at each resolution, We and angle given: beta_max against the band's
    centre and wall time, as impact_variants.csv and a speed-accuracy chart with one series per variant."""
    jobs, keys = [], []
    for n in args.resolutions:
        for theta in args.angles:
            for we in args.weber:
                for name, change in VARIANTS.items():
                    s = scene(we, theta, n, end_time, False, full=change is None)
                    if change is not None:
                        s = change(s)
                    slug = "".join(c if c.isalnum() else "_" for c in name)
                    jobs.append((s, os.path.join(args.out, "variants", f"R{n:g}_theta{theta:g}_We{we:g}_{slug}")))
                    keys.append((name, we, theta, n))
    print(f"impact variants: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)
    rows, points = [], []
    for (name, we, theta, n), record in zip(keys, records):
        if record["returncode"] != 0:
            rows.append({"variant": name, "weber": we, "theta_deg": theta, "particles_per_radius": n, "beta_max_wetted": "",
                         "relative_error_vs_band_centre": "", "rebound_ms": "", "wall_seconds": round(record["wall_seconds"], 1),
                         "outcome": record["message"]})
            continue
        fit, _ = analyse(record, we, theta, n, False)
        centre = (fit["pasandideh_fard"] + fit["laan"]) / 2
        error = abs(fit["beta_max_wetted"] - centre) / centre
        rows.append({"variant": name, "weber": we, "theta_deg": theta, "particles_per_radius": n,
                     "beta_max_wetted": fit["beta_max_wetted"], "relative_error_vs_band_centre": round(error, 4),
                     "rebound_ms": fit["rebound_ms"], "wall_seconds": fit["wall_seconds"], "outcome": "ok"})
        points.append({"label": f"R/dx {n:g}", "wall_seconds": fit["wall_seconds"], "error": error, "series": name})
        print(f"  {name}, We {we:g}, theta {theta:g}, R/dx {n:g}: beta_max {fit['beta_max_wetted']}, error {100 * error:.1f} %, "
              f"rebound {fit['rebound_ms']}, {fit['wall_seconds']} s")
    write_rows(os.path.join(args.out, "impact_variants.csv"), rows)
    speed_accuracy_chart(points, os.path.join(args.out, "impact_variants.png"),
                         f"Low-We impact, We = {'/'.join(f'{w:g}' for w in args.weber)}, θ0 = {'/'.join(f'{a:g}' for a in args.angles)}°: variants",
                         "|β_max − band centre| / band centre")


def air_comparison(args, end_time):
    """Each resolution, angle and We with and without air (water/air, density ratio 830), to end_time:
    beta_max, its time and the lateral beta_max side by side, the relative difference, and each run's
    wall time and particle count, as impact_air_comparison.csv; beta(t) of both in impact_air_beta_t.png.
    A third run per case is the free surface at sigma / 1.18, the free-surface set-up's own effective
    sigma (common.sigma_matched). Air is said to change the result where beta_max with air differs
    by more than 5 % (the finer of the error levels) from that run, or the rebound differs."""
    jobs, keys = [], []
    for n in args.resolutions:
        for theta in args.angles:
            for we in args.weber:
                name = os.path.join(args.out, f"R{n:g}_theta{theta:g}_We{we:g}")
                for model, (air, change, suffix, _, _) in AIR_MODELS.items():
                    jobs.append((change(scene(we, theta, n, end_time, air)), name + suffix))
                    keys.append((we, theta, n, model))
    print(f"impact air comparison: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)
    results, histories = {}, {}
    for (we, theta, n, model), record in zip(keys, records):
        if record["returncode"] != 0:
            results[(we, theta, n, model)] = None
            print(f"  We {we:g}, theta {theta:g}, R/dx {n:g}, {model}: failed: {record['message']}")
            continue
        results[(we, theta, n, model)], histories[(we, theta, n, model)] = analyse(record, we, theta, n, AIR_MODELS[model][0])
    rows = []
    for (we, theta, n, model) in keys:
        if model != "free":
            continue
        free, gas, matched = (results[(we, theta, n, m)] for m in ("free", "air", "matched"))
        if free is None or gas is None or matched is None:
            rows.append({"weber": we, "theta_deg": theta, "particles_per_radius": n, "outcome": "a run failed"})
            continue
        change = gas["beta_max_wetted"] / free["beta_max_wetted"] - 1
        rows.append({"weber": we, "theta_deg": theta, "particles_per_radius": n, "end_tau": args.end,
                     "beta_max_free_surface": free["beta_max_wetted"], "beta_max_air": gas["beta_max_wetted"],
                     "beta_max_change": round(change, 4),
                     "beta_max_free_surface_sigma_matched": matched["beta_max_wetted"],
                     "beta_max_change_sigma_matched": round(gas["beta_max_wetted"] / matched["beta_max_wetted"] - 1, 4),
                     "t_beta_max_ms_free_surface": free["t_beta_max_ms"], "t_beta_max_ms_air": gas["t_beta_max_ms"],
                     "beta_lateral_free_surface": free["beta_max_lateral"], "beta_lateral_air": gas["beta_max_lateral"],
                     "rebound_ms_free_surface": free["rebound_ms"], "rebound_ms_air": gas["rebound_ms"],
                     "particles_free_surface": free["fluid_particles"], "particles_air": gas["fluid_particles"],
                     "wall_seconds_free_surface": free["wall_seconds"], "wall_seconds_air": gas["wall_seconds"],
                     "cost_ratio": round(gas["wall_seconds"] / free["wall_seconds"], 1),
                     "air_changes_result": int(abs(gas["beta_max_wetted"] / matched["beta_max_wetted"] - 1) > 0.05 or
                                               free["rebound_ms"] != gas["rebound_ms"]),
                     "outcome": "ok"})
        print(f"  We {we:g}, theta {theta:g}, R/dx {n:g}: beta_max {free['beta_max_wetted']} free surface, "
              f"{gas['beta_max_wetted']} with air ({100 * change:+.1f} %), {free['wall_seconds']} s against {gas['wall_seconds']} s")
    write_rows(os.path.join(args.out, "impact_air_comparison.csv"), rows)
    # The speed-accuracy chart of the three models: per resolution, the mean over the cases of
    # |beta_max - b| / b (b the band's centre) against the summed wall time.
    points = []
    for model, (_, _, _, _, series) in AIR_MODELS.items():
        for n in args.resolutions:
            mine = [results[k] for k in keys if k[2] == n and k[3] == model and results[k] is not None]
            if not mine:
                continue
            centre = [(f["pasandideh_fard"] + f["laan"]) / 2 for f in mine]
            points.append({"label": f"R/dx {n:g}", "series": series, "wall_seconds": sum(f["wall_seconds"] for f in mine),
                           "error": sum(abs(f["beta_max_wetted"] - c) / c for f, c in zip(mine, centre)) / len(mine)})
    write_rows(os.path.join(args.out, "impact_air_speed_accuracy.csv"),
               [{"model": p["series"], "resolution": p["label"], "wall_seconds": round(p["wall_seconds"], 1),
                 "mean_relative_error_vs_band_centre": round(p["error"], 4)} for p in points])
    if args.no_plots:
        return
    speed_accuracy_chart(points, os.path.join(args.out, "impact_air_speed_accuracy.png"),
                         "Low-We impact with and without air (We 20, to 1 τ)", "mean |β_max − band centre| / band centre")
    fig, axes = plt.subplots(1, len(args.angles), figsize=(5 * len(args.angles), 4), squeeze=False)
    for ax, theta in zip(axes[0], args.angles):
        for (we, th, n, model), history in sorted(histories.items()):
            if th != theta:
                continue
            _, _, _, style, what = AIR_MODELS[model]
            ax.plot([h["t_ms"] for h in history], [h["beta_wetted"] for h in history], style,
                    label=f"We = {we:g}, R/dx = {n:g}, {what}")
        ax.set(xlabel="t − t_contact [ms]", ylabel="β = D / D0 (wetted)", title=f"θ0 = {theta:g}°: with and without air")
        ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, "impact_air_beta_t.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--resolutions", type=float, nargs="+", default=[10])
    parser.add_argument("--weber", type=float, nargs="+", default=[10, 20, 40])
    parser.add_argument("--angles", type=float, nargs="+", default=[120, 160])
    parser.add_argument("--air", action="store_true", help="with air (water/air at density ratio 830)")
    parser.add_argument("--full", action="store_true", help="the whole drop, no symmetry planes")
    parser.add_argument("--variants", action="store_true",
                        help="instead: the speed-for-accuracy variants (full domain, time-step factor, pairwise cutoff)")
    parser.add_argument("--air-comparison", action="store_true",
                        help="instead: each case with and without air, side by side (impact_air_comparison.csv)")
    parser.add_argument("--end", type=float, default=3.5, help="end time in units of tau = sqrt(rho R^3/sigma)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", help="default: out/validation/impact (impact_air with --air-comparison)")
    parser.add_argument("--check", type=float, metavar="TOL",
                        help="exit 1 unless every run's beta_max lies in the Pasandideh-Fard-Laan band widened by TOL "
                             "(full case: 0.15; the reduced test: 0.25), the drop rebounds on walls of 150 deg or more "
                             "at We <= 20 and stays on the others")
    parser.add_argument("--no-plots", action="store_true")
    args = parser.parse_args()
    args.out = args.out or os.path.join(ROOT, "out", "validation", "impact_air" if args.air_comparison else "impact")
    end_time = args.end * capillary_time(0.5 * DIAMETER)  # a rebounding drop leaves after about 2.6 tau
    if args.variants:
        variants(args, end_time)
        return
    if args.air_comparison:
        air_comparison(args, end_time)
        return

    jobs, keys = [], []
    tag = ("_air" if args.air else "") + ("_full" if args.full else "")
    for n in args.resolutions:
        for theta in args.angles:
            for we in args.weber:
                jobs.append((scene(we, theta, n, end_time, args.air, args.full),
                             os.path.join(args.out, f"R{n:g}_theta{theta:g}_We{we:g}{tag}")))
                keys.append((we, theta, n))
    print(f"impact: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)
    fits, histories = [], {}
    for (we, theta, n), record in zip(keys, records):
        if record["returncode"] != 0:
            print(f"  We {we:g}, theta {theta:g}, R/dx {n:g}: failed: {record['message']}")
            continue
        fit, history = analyse(record, we, theta, n, args.air)
        fits.append(fit)
        histories.setdefault(n, []).extend(history)
        print(f"  We {we:g}, theta {theta:g}, R/dx {n:g}: beta_max {fit['beta_max_wetted']} (lateral {fit['beta_max_lateral']}), "
              f"band [{fit['band_low']}, {fit['band_high']}], rebound {fit['rebound_ms']} ms, {fit['wall_seconds']} s")
    failures = [f"We {we:g}, theta {theta:g}, R/dx {n:g}: failed" for (we, theta, n), r in zip(keys, records)
                if r["returncode"] != 0]
    if args.check is not None:
        failures += check(fits, args.check)
        for failure in failures:
            print(f"  check failed: {failure}")
    if not fits:
        sys.exit(1 if failures else 0)
    write_rows(os.path.join(args.out, f"impact_fits{tag}.csv"), fits)
    for n, rows in histories.items():
        write_rows(os.path.join(args.out, f"beta_t_R{n:g}{tag}.csv"), rows)
    if args.no_plots:
        sys.exit(1 if failures else 0)

    fig, axes = plt.subplots(1, len(args.angles), figsize=(5 * len(args.angles), 4), squeeze=False)
    for ax, theta in zip(axes[0], args.angles):
        wes = [10 * 4 ** (k / 40) for k in range(41)]
        cor = [correlations(we, theta) for we in wes]
        ax.fill_between(wes, [0.85 * min(c[0], c[1]) for c in cor], [1.15 * max(c[0], c[1]) for c in cor], color="0.9",
                        label="Pasandideh-Fard–Laan band ± 15 %")
        ax.plot(wes, [c[0] for c in cor], "k-", lw=0.8, label="Pasandideh-Fard et al. 1996")
        ax.plot(wes, [c[1] for c in cor], "k--", lw=0.8, label="Laan et al. 2014")
        if theta >= 150:
            ax.plot(wes, [c[2] for c in cor], "k:", lw=0.8, label="Clanet et al. 2004, 0.9 We^¼")
        for n in sorted(histories):
            pts = [f for f in fits if f["theta_deg"] == theta and f["particles_per_radius"] == n]
            ax.plot([f["weber"] for f in pts], [f["beta_max_wetted"] for f in pts], "o", label=f"wetted, R/dx = {n:g}")
            ax.plot([f["weber"] for f in pts], [f["beta_max_lateral"] for f in pts], "s", mfc="none", label=f"lateral, R/dx = {n:g}")
        ax.set(xscale="log", xlabel="We", ylabel="β_max", title=f"θ0 = {theta:g}°" + (" (with air)" if args.air else ""))
        ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, f"impact_beta_max{tag}.png"))

    if len(histories) > 1:
        # Error of each resolution: the mean over its runs of |beta_max - b| / b, b the mean of the two
        # correlations (the band's centre), against the summed wall time of its runs.
        points, rows = [], []
        for n in sorted(histories):
            mine = [f for f in fits if f["particles_per_radius"] == n]
            centre = [(f["pasandideh_fard"] + f["laan"]) / 2 for f in mine]
            error = sum(abs(f["beta_max_wetted"] - c) / c for f, c in zip(mine, centre)) / len(mine)
            seconds = sum(f["wall_seconds"] for f in mine)
            rows.append({"particles_per_radius": n, "runs": len(mine), "wall_seconds_all_runs": round(seconds, 1),
                         "mean_relative_error_vs_band_centre": round(error, 4),
                         "in_band": sum(f["in_band"] for f in mine)})
            points.append({"label": f"R/dx {n:g}", "wall_seconds": seconds, "error": error,
                           "series": "with air" if args.air else "free surface"})
        write_rows(os.path.join(args.out, f"impact_speed_accuracy{tag}.csv"), rows)
        speed_accuracy_chart(points, os.path.join(args.out, f"impact_speed_accuracy{tag}.png"),
                             "Low-We impact: β_max error against cost", "mean |β_max − band centre| / band centre")

    finest = max(histories)
    fig, axes = plt.subplots(1, len(args.angles), figsize=(5 * len(args.angles), 4), squeeze=False)
    for ax, theta in zip(axes[0], args.angles):
        for we in args.weber:
            rows = [h for h in histories[finest] if h["theta_deg"] == theta and h["weber"] == we]
            line, = ax.plot([h["t_ms"] for h in rows], [h["beta_wetted"] for h in rows], "-", label=f"We = {we:g}, wetted")
            ax.plot([h["t_ms"] for h in rows], [h["beta_lateral"] for h in rows], ":", color=line.get_color(), label="lateral")
        ax.set(xlabel="t − t_contact [ms]", ylabel="β = D / D0", title=f"θ0 = {theta:g}°, R/dx = {finest:g}")
        ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, f"impact_beta_t{tag}.png"))
    if failures:
        sys.exit(1)


def check(fits, tolerance):
    """the criteria for each run: beta_max (wetted) inside the band of the two correlations widened
    by `tolerance`; on a wall of 150 deg or more at We <= 20 the drop rebounds (Richard et al.: bouncing
    drops leave after about 2.6 tau), on the others it stays. Returns what failed (empty: passed)."""
    failures = []
    for f in fits:
        where = f"We {f['weber']:g}, theta {f['theta_deg']:g}, R/dx {f['particles_per_radius']:g}"
        lo = (1 - tolerance) * min(f["pasandideh_fard"], f["laan"])
        hi = (1 + tolerance) * max(f["pasandideh_fard"], f["laan"])
        if not lo <= f["beta_max_wetted"] <= hi:
            failures.append(f"{where}: beta_max {f['beta_max_wetted']} outside [{lo:.3f}, {hi:.3f}]")
        rebounded = f["rebound_ms"] != "none"
        if f["theta_deg"] >= 150 and f["weber"] <= 20 and not rebounded:
            failures.append(f"{where}: the drop did not rebound")
        if f["theta_deg"] < 150 and rebounded:
            failures.append(f"{where}: the drop rebounded after {f['rebound_ms']} ms")
    return failures


if __name__ == "__main__":
    main()
