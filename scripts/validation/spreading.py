#!/usr/bin/python3
"""Validation case 1: spreading of a water drop placed on partially wetting walls (seed §4.2, after
Bird, Mandre & Stone, PRL 100 (2008) 234501).

A drop of radius R = 0.82 mm (Bird's) is placed on a flat plate with no impact velocity, gravity on,
as a quarter by symmetry. Its contact radius r(t) (the footprint of the fluid particles within dx of
the wall, the series' contact_radius_m) is fitted with r/R = C ((t - t0)/tau)^alpha over
(t - t0)/tau in [0.1, 1], tau = sqrt(rho R^3 / sigma) = 2.75 ms, t0 the first time the footprint is
non-empty. The criterion: alpha falls with the contact angle, and is 0.5 +- 0.1 for the
most wetting wall.

Usage: scripts/validation/spreading.py [--resolutions 20] [--angles 30 60 90 120 150] [--out DIR]
       scripts/validation/spreading.py --air-comparison --resolutions 6 8 --angles 30 90 150 --out DIR
Writes DIR/spreading_fits.csv, DIR/r_t_R<n>.csv and DIR/spreading.png, DIR/spreading_alpha.png.
"""
import argparse
import math
import os

import matplotlib.pyplot as plt

from common import (AIR_MODELS, ROOT, capillary_time, in_air, interpolate, power_law_fit, rms_relative, read_series, run_all, speed_accuracy_chart,
                    write_rows)
from csv_figure import save

RADIUS = 0.82e-3
FIT_WINDOW = (0.1, 1.0)
CONTACT = "plate/box:contact_radius_m"
LEAKED = "plate/box:particles_in_wall"


def scene(theta, per_radius, end_over_tau, air=False):
    R = RADIUS
    dx = R / per_radius
    tau = capillary_time(R)
    span = 3.2 * R  # the 30 deg cap's base is 2.13 R (a spherical cap of the drop's volume)
    depth = max(0.6e-3, 6 * dx)
    s = {
        "name": "spreading",
        "fluids": [{"name": "water", "preset": "water_20C"}],
        # The lowest lattice layer of the drop sits dx/2 or 3dx/2 above the wall: it touches at once.
        "bodies": [{"shape": "sphere", "fluid": "water", "diameter": 2 * R, "centre": [0.0, 0.0, R + 0.5 * dx]}],
        "walls": [{"name": "plate", "box": {"lower": [-0.6 * R, -0.6 * R, -depth], "upper": [span, span, 0.0]},
                   "contact_angle": theta}],
        "symmetry": [{"axis": "x", "at": 0.0, "fluid_side": "+"}, {"axis": "y", "at": 0.0, "fluid_side": "+"}],
        "resolution": {"particles_per_radius": per_radius},
        "gravity": [0.0, 0.0, -9.81],
        "end_time": end_over_tau * tau,
        "output": {"directory": "", "interval": end_over_tau * tau / 4, "series_interval": tau / 200},
        "domain": {"lower": [0.0, 0.0, -depth], "upper": [span, span, 2.6 * R]},
    }
    if air:
        in_air(s, span, dx, overhang=0.5 * R)
    return s


def analyse(record, theta, per_radius):
    tau = capillary_time(RADIUS)
    series = read_series(record["series"])
    t, r = series["time_s"], series[CONTACT]
    first = next((k for k, v in enumerate(r) if v > 0), None)
    t0 = t[first] if first is not None else math.nan
    rel_t = [(a - t0) / tau for a in t]
    rel_r = [b / RADIUS for b in r]
    alpha, C, n = power_law_fit(rel_t, rel_r, *FIT_WINDOW)
    fit = {"theta_deg": theta, "particles_per_radius": per_radius, "alpha": round(alpha, 4), "C": round(C, 4),
           "fit_points": n, "t0_over_tau": round(t0 / tau, 5), "r_end_over_R": round(rel_r[-1], 4),
           "fluid_particles": int(series["fluid_particles"][0]), "wall_particles": int(series["wall_particles"][0]),
           "most_in_wall": int(max(series[LEAKED])),
           "wall_seconds": round(record["wall_seconds"], 1), "threads": record["threads"]}
    history = [{"theta_deg": theta, "t_over_tau": round(a, 6), "r_over_R": round(b, 6)} for a, b in zip(rel_t, rel_r)]
    return fit, history


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--resolutions", type=float, nargs="+", default=[20])
    parser.add_argument("--angles", type=float, nargs="+", default=[30, 60, 90, 120, 150])
    parser.add_argument("--end", type=float, default=1.2, help="end time over tau")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "validation", "spreading"))
    parser.add_argument("--check", type=float, metavar="TOL",
                        help="exit 1 unless, at every resolution, alpha falls with the angle and the most wetting "
                             "wall's alpha is 0.5 +- TOL (full case: 0.1; the reduced test: 0.15)")
    parser.add_argument("--no-plots", action="store_true")
    parser.add_argument("--air-comparison", action="store_true",
                        help="instead: each case free surface, free surface at sigma / 1.18 and in air, side by side "
                             "(spreading_air_comparison.csv)")
    args = parser.parse_args()
    if args.air_comparison:
        air_comparison(args)
        return

    jobs, keys = [], []
    for n in args.resolutions:
        for theta in args.angles:
            jobs.append((scene(theta, n, args.end), os.path.join(args.out, f"R{n:g}_theta{theta:g}")))
            keys.append((theta, n))
    print(f"spreading: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)

    fits, histories = [], {}
    for (theta, n), record in zip(keys, records):
        if record["returncode"] != 0:
            fits.append({"theta_deg": theta, "particles_per_radius": n, "alpha": math.nan, "C": math.nan,
                         "fit_points": 0, "t0_over_tau": math.nan, "r_end_over_R": math.nan, "fluid_particles": 0,
                         "wall_particles": 0, "most_in_wall": 0, "wall_seconds": round(record["wall_seconds"], 1),
                         "threads": record["threads"]})
            continue
        fit, history = analyse(record, theta, n)
        fits.append(fit)
        histories.setdefault(n, []).extend(history)
    write_rows(os.path.join(args.out, "spreading_fits.csv"), fits)
    for n, rows in histories.items():
        write_rows(os.path.join(args.out, f"r_t_R{n:g}.csv"), rows)
    for f in fits:
        print(f"  R/dx {f['particles_per_radius']:g}, theta {f['theta_deg']:g}: alpha = {f['alpha']}, C = {f['C']}, "
              f"{f['wall_seconds']} s, at most {f['most_in_wall']} through the first wall layer")

    failures = check(fits, args.check) if args.check is not None else []
    if len(histories) > 1 and not args.no_plots:
        speed_accuracy(args.out, fits, histories, min(args.angles))
    # r/R against t/tau at the finest resolution, each angle with its fit, and t^1/2 for reference.
    finest = max(histories) if histories else None
    if finest is not None and not args.no_plots:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        rows = histories[finest]
        for theta in args.angles:
            pts = [(h["t_over_tau"], h["r_over_R"]) for h in rows if h["theta_deg"] == theta and h["t_over_tau"] > 0]
            if not pts:
                continue
            fit = next(f for f in fits if f["theta_deg"] == theta and f["particles_per_radius"] == finest)
            line, = ax.loglog([p[0] for p in pts], [p[1] for p in pts], ".", ms=3, label=f"{theta:g}°: α = {fit['alpha']:.2f}")
            if math.isfinite(fit["alpha"]):
                ts = [FIT_WINDOW[0] * (FIT_WINDOW[1] / FIT_WINDOW[0]) ** (k / 20) for k in range(21)]
                ax.loglog(ts, [fit["C"] * s ** fit["alpha"] for s in ts], "-", color=line.get_color(), lw=1)
        ts = [0.01 * 100 ** (k / 20) for k in range(21)]
        ax.loglog(ts, [s**0.5 for s in ts], "k--", lw=0.8, label="(t/τ)^½ (Biance et al. 2004)")
        for edge in FIT_WINDOW:
            ax.axvline(edge, color="0.7", lw=0.6)
        ax.set(xlabel="(t − t0) / τ", ylabel="r / R", title=f"Spreading, R = 0.82 mm, R/dx = {finest:g} (grey: fit window)")
        ax.legend(fontsize=8)
        save(fig, os.path.join(args.out, "spreading.png"))

        fig, ax = plt.subplots(figsize=(5, 4))
        for n in sorted(histories):
            pts = [(f["theta_deg"], f["alpha"]) for f in fits if f["particles_per_radius"] == n and math.isfinite(f["alpha"])]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"R/dx = {n:g}")
        ax.axhspan(0.4, 0.6, color="0.9", label="α = 0.5 ± 0.1 (most wetting)")
        ax.set(xlabel="equilibrium contact angle θ0 [°]", ylabel="α of r ∝ t^α, t/τ ∈ [0.1, 1]")
        ax.legend(fontsize=8)
        save(fig, os.path.join(args.out, "spreading_alpha.png"))
        shapes(args.out, finest, min(args.angles), max(args.angles))
    for failure in failures:
        print(f"spreading: FAILED: {failure}")
    if failures:
        raise SystemExit(1)


def rms_relative_difference(history, reference):
    """The RMS relative difference of r(t) from a reference run's over the fit window, all the angles
    both hold (each history: rows of theta_deg, t_over_tau, r_over_R)."""
    curves = {}
    for h in reference:
        curves.setdefault(h["theta_deg"], []).append((h["t_over_tau"], h["r_over_R"]))
    return rms_relative((h["r_over_R"], interpolate(curves.get(h["theta_deg"], []), h["t_over_tau"])) for h in history
                        if FIT_WINDOW[0] <= h["t_over_tau"] <= FIT_WINDOW[1])


def air_comparison(args):
    """Each resolution and angle three times (common.AIR_MODELS): free surface, free surface at
    sigma / 1.18 (the free-surface set-up's own effective sigma) and in air (water/air, density ratio
    830). Per case alpha of each, the RMS difference of r(t) in air from the sigma-matched free
    surface's over the fit window, the particle counts and wall times, as spreading_air_comparison.csv;
    r(t) of all three in spreading_air_r_t.png. Air is said to change the result where that RMS
    difference, or the relative change of alpha, exceeds 5 %."""
    jobs, keys = [], []
    for n in args.resolutions:
        for theta in args.angles:
            name = os.path.join(args.out, f"R{n:g}_theta{theta:g}")
            for model, (air, change, suffix, _, _) in AIR_MODELS.items():
                jobs.append((change(scene(theta, n, args.end, air)), name + suffix))
                keys.append((theta, n, model))
    print(f"spreading air comparison: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)
    results = {}
    for key, record in zip(keys, records):
        if record["returncode"] != 0:
            print(f"  theta {key[0]:g}, R/dx {key[1]:g}, {key[2]}: failed: {record['message']}")
            results[key] = None
            continue
        results[key] = analyse(record, key[0], key[1])
    rows = []
    for theta, n, model in keys:
        if model != "free":
            continue
        runs = [results[(theta, n, m)] for m in ("free", "matched", "air")]
        if any(r is None for r in runs):
            rows.append({"theta_deg": theta, "particles_per_radius": n, "outcome": "a run failed"})
            continue
        (free, free_h), (matched, matched_h), (gas, gas_h) = runs
        rms_matched = rms_relative_difference(gas_h, matched_h)
        alpha_change = gas["alpha"] / matched["alpha"] - 1
        rows.append({"theta_deg": theta, "particles_per_radius": n, "end_tau": args.end,
                     "alpha_free_surface": free["alpha"], "alpha_sigma_matched": matched["alpha"], "alpha_air": gas["alpha"],
                     "alpha_change_vs_sigma_matched": round(alpha_change, 4),
                     "r_end_free_surface": free["r_end_over_R"], "r_end_sigma_matched": matched["r_end_over_R"],
                     "r_end_air": gas["r_end_over_R"],
                     "r_t_rms_air_vs_free": round(rms_relative_difference(gas_h, free_h), 4),
                     "r_t_rms_air_vs_sigma_matched": round(rms_matched, 4),
                     "particles_free_surface": free["fluid_particles"], "particles_air": gas["fluid_particles"],
                     "wall_seconds_free_surface": free["wall_seconds"], "wall_seconds_air": gas["wall_seconds"],
                     "cost_ratio": round(gas["wall_seconds"] / free["wall_seconds"], 1),
                     "air_changes_result": int(rms_matched > 0.05 or abs(alpha_change) > 0.05), "outcome": "ok"})
        print(f"  theta {theta:g}, R/dx {n:g}: alpha {free['alpha']} free surface, {matched['alpha']} sigma-matched, "
              f"{gas['alpha']} with air; r(t) in air {100 * rms_matched:.1f} % RMS from the sigma-matched run; "
              f"{free['wall_seconds']} s against {gas['wall_seconds']} s")
    write_rows(os.path.join(args.out, "spreading_air_comparison.csv"), rows)
    if args.no_plots:
        return
    fig, axes = plt.subplots(1, len(args.angles), figsize=(4.5 * len(args.angles), 4), squeeze=False)
    for ax, theta in zip(axes[0], args.angles):
        for (th, n, model), result in results.items():
            if th != theta or result is None:
                continue
            _, _, _, style, what = AIR_MODELS[model]
            pts = [(h["t_over_tau"], h["r_over_R"]) for h in result[1] if h["t_over_tau"] > 0]
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], style, lw=1,
                      label=f"R/dx = {n:g}, {what}: α = {result[0]['alpha']:.3f}")
        for edge in FIT_WINDOW:
            ax.axvline(edge, color="0.7", lw=0.6)
        ax.set(xlabel="(t − t0) / τ", ylabel="r / R", title=f"θ0 = {theta:g}°: with and without air")
        ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, "spreading_air_r_t.png"))


def speed_accuracy(out, fits, histories, wetting):
    """Two errors per resolution against its wall time: the most wetting wall's |alpha - 0.5| (the
    reference, Biance et al.'s inertial t^(1/2)), and the RMS relative difference of r(t) from the
    finest run's over the fit window, all angles (self-convergence; the finest run has none)."""
    finest = max(histories)
    points, rows = [], []
    for n in sorted(histories):
        mine = [f for f in fits if f["particles_per_radius"] == n]
        seconds = sum(f["wall_seconds"] for f in mine)
        wet = next((f for f in mine if f["theta_deg"] == wetting), None)
        alpha_error = abs(wet["alpha"] - 0.5) if wet else math.nan
        r_error = rms_relative_difference(histories[n], histories[finest]) if n != finest else math.nan
        rows.append({"particles_per_radius": n, "wall_seconds_all_angles": round(seconds, 1),
                     "alpha_error_wetting": round(alpha_error, 4), "r_t_rms_vs_finest": round(r_error, 4)})
        points.append({"label": f"R/dx {n:g}", "wall_seconds": seconds, "error": alpha_error, "series": f"|α({wetting:g}°) − 0.5|"})
        if math.isfinite(r_error):
            points.append({"label": f"R/dx {n:g}", "wall_seconds": seconds, "error": r_error,
                           "series": f"r(t) vs R/dx {finest:g}, RMS relative"})
    write_rows(os.path.join(out, "spreading_speed_accuracy.csv"), rows)
    speed_accuracy_chart(points, os.path.join(out, "spreading_speed_accuracy.png"), "Spreading: error against cost (five walls)",
                         "error")


def shapes(out, per_radius, wetting, repelling):
    """The paper's Fig. 4a: the most and the least wetting drop side by side at equal times, as the
    slice of particles next to the plane y = 0 (x mirrored to show the whole drop)."""
    try:
        import h5py
    except ImportError:
        print("spreading: no h5py, no picture of the drop shapes")
        return
    tau = capillary_time(RADIUS)
    runs = [(theta, os.path.join(out, f"R{per_radius:g}_theta{theta:g}", "spreading.h5")) for theta in (wetting, repelling)]
    if not all(os.path.exists(path) for _, path in runs):
        return
    with h5py.File(runs[0][1], "r") as f:
        steps = sorted(f.keys())
    fig, axes = plt.subplots(2, len(steps), figsize=(2.6 * len(steps), 3.4), squeeze=False, sharex=True, sharey=True)
    dx = RADIUS / per_radius
    for row, (theta, path) in enumerate(runs):
        with h5py.File(path, "r") as f:
            for col, step in enumerate(sorted(f.keys())[: len(steps)]):
                x = f[step]["fluid"]["position"][:]
                t = f[step].attrs.get("time", math.nan)
                cut = x[(x[:, 1] > 0) & (x[:, 1] < dx) & (x[:, 0] > 0)]
                ax = axes[row][col]
                for sign in (1, -1):
                    ax.plot(sign * cut[:, 0] / RADIUS, cut[:, 2] / RADIUS, ".", ms=1.5, color="tab:blue")
                ax.axhline(0, color="k", lw=0.8)
                ax.set_aspect("equal")
                ax.set_title(f"{theta:g}°, t/τ = {float(t) / tau:.2f}", fontsize=8)
                ax.tick_params(labelsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("x / R", fontsize=8)
    save(fig, os.path.join(out, "spreading_shapes.png"))


def check(fits, tolerance):
    """the criterion at each resolution: alpha falls with the contact angle, and the most
    wetting wall's alpha is 0.5 +- tolerance; and no particle ever through the first wall layer (a leak).
    Returns what failed (empty: passed)."""
    failures = []
    for n in sorted({f["particles_per_radius"] for f in fits}):
        rows = sorted((f for f in fits if f["particles_per_radius"] == n), key=lambda f: f["theta_deg"])
        alphas = [f["alpha"] for f in rows]
        if not all(math.isfinite(a) for a in alphas):
            failures.append(f"R/dx {n:g}: a run failed or gave no fit")
            continue
        for f in rows:
            if f.get("most_in_wall", 0) > 0:
                failures.append(f"R/dx {n:g}, {f['theta_deg']:g} deg: {f['most_in_wall']} particles through the first wall layer")
        if abs(alphas[0] - 0.5) > tolerance:
            failures.append(f"R/dx {n:g}: alpha = {alphas[0]:.3f} at {rows[0]['theta_deg']:g} deg, not 0.5 +- {tolerance:g}")
        for a, b in zip(rows, rows[1:]):
            if not b["alpha"] < a["alpha"]:
                failures.append(f"R/dx {n:g}: alpha does not fall from {a['theta_deg']:g} deg ({a['alpha']:.3f}) "
                                f"to {b['theta_deg']:g} deg ({b['alpha']:.3f})")
    return failures


if __name__ == "__main__":
    main()
