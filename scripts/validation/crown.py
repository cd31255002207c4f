#!/usr/bin/python3
"""Validation case 3: high-We impact of a water drop on a liquid film (seed §4.3b, after Weiss & Yarin
1999; Yarin & Weiss 1995).

A D = 2 mm water drop falls at U onto a water film of thickness H on a flat 60 deg plate, no air,
gravity on, as a quarter by symmetry (R/dx >= 20 for the fit). We = rho U^2 D / sigma.
Crown base radius r_c (the crown wall's foot, where it meets the film): from each snapshot the
liquid column thickness h(r) = (particles in the annulus r..r+dx) dx^3 / (annulus area) is formed
over the quarter, counting the liquid below H + 0.3 D only (the crown's foot, not its outward-leaning
rim); the undisturbed film reads h = H, the crown wall far more. r_c is the outermost radius from
which two consecutive bins inward both hold h >= 1.5 H.
Fit: r_c/D = C (tU/D - t0)^n over tU/D in [1, 4] (t from the first contact with the film), t0 free
(a grid over t0, least squares in log-log for C and n at each). Criteria: n = 0.5 +- 0.05;
C(H1)/C(H2) = (H1/H2)^(-1/4) within 10 %; C against Yarin-Weiss (2/(3 H/D))^(1/4) reported.

Status: run at R/dx = 8-20 (R/dx = 20: 34 and 43 min on 2 threads; n = 0.335 and 0.395, a miss that
does not shrink with resolution; a weaker pair force raises n: docs/validation.md, section 3).

Usage: scripts/validation/crown.py [--resolutions 20] [--films 0.2 0.4] [--weber 500]
       scripts/validation/crown.py --air-comparison --resolutions 8 --films 0.4 --end 1.5 --compare-from 0.5 --out DIR
       scripts/validation/crown.py --resolutions 8 --check-scaling 0.15 [--check-exponent 0.1] --no-plots --out DIR
         (the reduced tests: exit status 1 when a criterion fails)
Writes DIR/crown_fits.csv, DIR/crown_radius.csv, DIR/crown_radius.png, DIR/crown_shapes.png.
"""
import argparse
import math
import os
import sys

import matplotlib.pyplot as plt

from common import AIR_MODELS, ROOT, impact_speed, interpolate, read_series, rms_relative, run_all, write_rows
from csv_figure import save

DIAMETER = 2.0e-3
FIT_WINDOW = (1.0, 4.0)


def yarin_weiss(film):
    """The prefactor of r_c/D = C (tU/D)^(1/2): (2/(3 H/D))^(1/4) (Yarin & Weiss 1995)."""
    return (2 / (3 * film)) ** 0.25


def scene(weber, film, per_radius, end_over, snapshots, wall_slip="no_slip", air=False):
    R = 0.5 * DIAMETER
    dx = R / per_radius
    U = impact_speed(weber, DIAMETER)
    H = film * DIAMETER
    # The crown reaches about C sqrt(end) D by the end; a margin of 0.4 D for the film beyond it.
    # A whole number of lattice steps: the film's last column then lies dx/2 from the far mirror plane
    # and its image dx away (0.11 dx from it at H/D = 0.4 blew the run up at its first step).
    span = math.ceil((yarin_weiss(film) * math.sqrt(end_over) + 0.4) * DIAMETER / dx) * dx
    depth = 5 * dx  # the wall layers cover the pairwise cutoff H_pf = 4 dx and the kernel support
    end_time = end_over * DIAMETER / U
    s = {
        "name": "crown",
        "fluids": [{"name": "water", "preset": "water_20C"}],
        "bodies": [{"shape": "sphere", "fluid": "water", "diameter": DIAMETER, "centre": [0.0, 0.0, H + R + 1.5 * dx],
                    "velocity": [0.0, 0.0, -U]},
                   {"shape": "film", "fluid": "water", "wall": "plate", "thickness": H, "lower": [0.0, 0.0, 0.0],
                    "upper": [span, span, H + dx]}],
        "walls": [{"name": "plate", "box": {"lower": [-0.5 * R, -0.5 * R, -depth], "upper": [span + 0.5 * R, span + 0.5 * R, 0.0]},
                   "contact_angle": 60}],
        # The quarter's planes through the axis, and mirrors at the far sides: there a free film edge
        # would retract at the Taylor-Culick speed sqrt(2 sigma / (rho H)) (0.6 m/s at H/D = 0.2, 0.6 D
        # by tU/D = 4) and send its rim in towards the crown; mirrored, the film is unbounded.
        "symmetry": [{"axis": "x", "at": 0.0, "fluid_side": "+"}, {"axis": "y", "at": 0.0, "fluid_side": "+"},
                     {"axis": "x", "at": span, "fluid_side": "-"}, {"axis": "y", "at": span, "fluid_side": "-"}],
        "resolution": {"particles_per_radius": per_radius},
        "wall_slip": wall_slip,
        "gravity": [0.0, 0.0, -9.81],
        "end_time": end_time,
        "output": {"directory": "", "interval": end_time / snapshots, "series_interval": end_time / 200},
        # Open above: splashed liquid leaves the run.
        "domain": {"lower": [0.0, 0.0, -depth], "upper": [span, span, H + 2.5 * DIAMETER]},
    }
    if air:
        # Air at 20 C fills the box; its top face holds the gas in (docs/scenes.md), and the far sides are
        # the mirrors already. The gas costs by its volume, so the box is cut to 1.5 D above the film:
        # the crown's wall stays below it to tU/D = 3 in the runs without air (its rim at about 1 D).
        s["gas"] = {"preset": "air_20C"}
        s["domain"]["upper"][2] = H + 1.5 * DIAMETER
    return s


# The column thickness that marks the crown's foot, in film thicknesses. 1.5 is the definition the
# criteria are judged on; the others show how much n depends on that choice (a definition that moved n
# by more than its tolerance would make the fit a reading of the threshold, not of the crown). The
# column counted ends at H + 0.3 D, i.e. 1.75 H on the H/D = 0.4 film, which bounds the choice above.
FOOT_THRESHOLD = 1.5
FOOT_THRESHOLDS_REPORTED = (1.25, 1.6)


def crown_radius(points, film_height, dx, span, threshold=FOOT_THRESHOLD):
    """r_c of one snapshot (see the module doc; `threshold` in film thicknesses); nan if no crown stands."""
    import numpy as np

    # Below H + 0.3 D only: the crown's foot, not its rim, which leans outwards, nor the droplets it sheds.
    x = points[(points[:, 0] > 0) & (points[:, 1] > 0) & (points[:, 2] < film_height + 0.3 * DIAMETER)]
    r = np.hypot(x[:, 0], x[:, 1])
    edges = np.arange(0, span + dx, dx)
    counts = np.histogram(r, bins=edges)[0]
    area = 0.25 * math.pi * (edges[1:] ** 2 - edges[:-1] ** 2)
    h = counts * dx**3 / area
    thick = h >= threshold * film_height
    for k in range(len(thick) - 1, 0, -1):
        if thick[k] and thick[k - 1]:
            return edges[k + 1]
    return math.nan


def fit_crown(t, r, window=FIT_WINDOW):
    """(C, n, t0, n_low, n_high) of r = C (t - t0)^n over the fit window, t0 on a grid in [-1, 0.9]
    (least squares in log-log at each t0; the best residual wins). n_low..n_high is the n range over the
    t0 whose residual exceeds the best by at most one residual variance (the one-sigma range of n with
    t0 profiled out): n and t0 trade off, and this says how well the data fix n."""
    best, profile = None, []
    for k in range(191):
        t0 = -1.0 + 0.01 * k
        pts = [(math.log(a - t0), math.log(b)) for a, b in zip(t, r)
               if window[0] <= a <= window[1] and a > t0 and b > 0 and math.isfinite(b)]
        if len(pts) < 4:
            continue
        m = len(pts)
        mx = sum(p[0] for p in pts) / m
        my = sum(p[1] for p in pts) / m
        sxx = sum((p[0] - mx) ** 2 for p in pts)
        n = sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx
        c = my - n * mx
        residual = sum((p[1] - c - n * p[0]) ** 2 for p in pts)
        profile.append((residual, n))
        if best is None or residual < best[0]:
            best = (residual, math.exp(c), n, t0, m)
    if best is None:
        return (math.nan,) * 5
    variance = best[0] / max(best[4] - 3, 1)  # three fitted parameters: C, n, t0
    near = [n for residual, n in profile if residual - best[0] <= variance]
    return (*best[1:4], min(near), max(near))


def analyse(record, directory, weber, film, per_radius, wall_slip, window=FIT_WINDOW):
    import h5py

    R = 0.5 * DIAMETER
    dx = R / per_radius
    U = impact_speed(weber, DIAMETER)
    H = film * DIAMETER
    path = os.path.join(directory, "crown.h5")
    rows = []
    with h5py.File(path, "r") as f:
        steps = sorted(f.keys())
        span = float(f[steps[0]]["fluid"]["position"][:, 0].max())
        # First contact: the drop's bottom (centre R + 1.5 dx above the film) arrives after 1.5 dx / U.
        t_contact = 1.5 * dx / U
        for step in steps:
            t = float(f[step].attrs["time"])
            fluid = f[step]["fluid"]
            points = fluid["position"][:]
            if "phase" in fluid:
                points = points[fluid["phase"][:].reshape(-1) == 0]  # the liquid; a modelled gas is phase 1
            row = {"film": film, "weber": weber, "particles_per_radius": per_radius, "wall_slip": wall_slip,
                   "tU_over_D": round((t - t_contact) * U / DIAMETER, 5),
                   "rc_over_D": round(crown_radius(points, H, dx, span) / DIAMETER, 5)}
            for threshold in FOOT_THRESHOLDS_REPORTED:
                row[f"rc_over_D_at_{threshold:g}H"] = round(crown_radius(points, H, dx, span, threshold) / DIAMETER, 5)
            rows.append(row)
    times = [r["tU_over_D"] for r in rows]
    C, n, t0, n_low, n_high = fit_crown(times, [r["rc_over_D"] for r in rows], window)
    fit = {"film": film, "weber": weber, "particles_per_radius": per_radius, "wall_slip": wall_slip, "C": round(C, 4), "n": round(n, 4),
           "n_low": round(n_low, 4), "n_high": round(n_high, 4),
           "t0": round(t0, 3), "yarin_weiss_C": round(yarin_weiss(film), 4), "C_over_yarin_weiss": round(C / yarin_weiss(film), 4),
           "wall_seconds": round(record["wall_seconds"], 1), "threads": record["threads"]}
    for threshold in FOOT_THRESHOLDS_REPORTED:
        C_t, n_t, *_ = fit_crown(times, [r[f"rc_over_D_at_{threshold:g}H"] for r in rows], window)
        fit[f"n_at_{threshold:g}H"], fit[f"C_at_{threshold:g}H"] = round(n_t, 4), round(C_t, 4)
    return fit, rows


def rms_relative_difference(rows, reference, window):
    """The RMS relative difference of r_c(t) from a reference run's, interpolated linearly to each
    snapshot time (the runs' snapshots fall on their own steps), over the window; snapshots where either
    run has no crown are skipped."""
    ref = sorted((r["tU_over_D"], r["rc_over_D"]) for r in reference if math.isfinite(r["rc_over_D"]))
    return rms_relative((r["rc_over_D"], interpolate(ref, r["tU_over_D"])) for r in rows
                        if window[0] <= r["tU_over_D"] <= window[1] and math.isfinite(r["rc_over_D"]))


def air_comparison(args):
    """Each resolution and film three times (common.AIR_MODELS): free surface, free surface at sigma / 1.18
    and in air (water/air, density ratio 830, the box cut to 1.5 D above the film), to args.end. Per case
    C, n and t0 of each over tU/D in [compare_from, min(4, end)], the RMS difference of r_c(t) in air
    from the sigma-matched free surface's there, the particle counts and wall times, as
    crown_air_comparison.csv; r_c(t) of all three in crown_air_radius.png. Air is said to change the
    result where that RMS difference exceeds 5 %, or, over a window of at least 2 D/U, n moves by more
    than the criterion's 0.05 (over a shorter one n is reported, not judged)."""
    window = (args.compare_from, min(FIT_WINDOW[1], args.end))
    jobs, keys = [], []
    for n in args.resolutions:
        for film in args.films:
            name = os.path.join(args.out, f"R{n:g}_H{film:g}_We{args.weber:g}_end{args.end:g}")
            for model, (air, change, suffix, _, _) in AIR_MODELS.items():
                jobs.append((change(scene(args.weber, film, n, args.end, args.snapshots, air=air)), name + suffix))
                keys.append((film, n, model, name + suffix))
    print(f"crown air comparison: {len(jobs)} runs, {args.jobs} at a time, {args.threads} threads each", flush=True)
    records = run_all(jobs, args.jobs, args.threads)
    results = {}
    for (film, n, model, directory), record in zip(keys, records):
        if record["returncode"] != 0:
            print(f"  H/D {film:g}, R/dx {n:g}, {model}: failed: {record['message']}")
            results[(film, n, model)] = None
            continue
        fit, history = analyse(record, directory, args.weber, film, n, "no_slip", window)
        fit["fluid_particles"] = int(read_series(record["series"])["fluid_particles"][0])
        results[(film, n, model)] = (fit, history)
    rows = []
    for film, n, model, _ in keys:
        if model != "free":
            continue
        runs = [results[(film, n, m)] for m in ("free", "matched", "air")]
        if any(r is None for r in runs):
            rows.append({"film": film, "particles_per_radius": n, "outcome": "a run failed"})
            continue
        (free, free_h), (matched, matched_h), (gas, gas_h) = runs
        rms = rms_relative_difference(gas_h, matched_h, window)
        rows.append({"film": film, "particles_per_radius": n, "weber": args.weber, "end_tU_over_D": args.end,
                     "fit_from": window[0], "fit_to": window[1],
                     "n_free_surface": free["n"], "n_sigma_matched": matched["n"], "n_air": gas["n"],
                     "C_free_surface": free["C"], "C_sigma_matched": matched["C"], "C_air": gas["C"],
                     "rc_rms_air_vs_free": round(rms_relative_difference(gas_h, free_h, window), 4),
                     "rc_rms_air_vs_sigma_matched": round(rms, 4),
                     "particles_free_surface": free["fluid_particles"], "particles_air": gas["fluid_particles"],
                     "wall_seconds_free_surface": free["wall_seconds"], "wall_seconds_air": gas["wall_seconds"],
                     "threads": gas["threads"], "cost_ratio": round(gas["wall_seconds"] / free["wall_seconds"], 1),
                     "air_changes_result": int(rms > 0.05 or (window[1] - window[0] >= 2 and abs(gas["n"] - matched["n"]) > 0.05)),
                     "outcome": "ok"})
        print(f"  H/D {film:g}, R/dx {n:g}: n {free['n']} free surface, {matched['n']} sigma-matched, {gas['n']} with air; "
              f"r_c(t) in air {100 * rms:.1f} % RMS from the sigma-matched run; {free['wall_seconds']} s against {gas['wall_seconds']} s")
    write_rows(os.path.join(args.out, "crown_air_comparison.csv"), rows)
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for (film, n, model), result in sorted(results.items()):
        if result is None:
            continue
        _, _, _, style, what = AIR_MODELS[model]
        pts = [(h["tU_over_D"], h["rc_over_D"]) for h in result[1] if math.isfinite(h["rc_over_D"])]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], style, marker="o", ms=3, lw=1,
                label=f"H/D = {film:g}, R/dx = {n:g}, {what}: n = {result[0]['n']:.2f}")
    for edge in window:
        ax.axvline(edge, color="0.7", lw=0.6)
    ax.set(xlabel="t U / D", ylabel="r_c / D", title=f"Crown base radius with and without air, We = {args.weber:g}")
    ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, "crown_air_radius.png"))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--resolutions", type=float, nargs="+", default=[20])
    parser.add_argument("--films", type=float, nargs="+", default=[0.2, 0.4], help="H/D")
    parser.add_argument("--weber", type=float, default=500)
    parser.add_argument("--end", type=float, default=4.2, help="end time in D/U")
    parser.add_argument("--snapshots", type=int, default=28)
    parser.add_argument("--jobs", type=int, default=1, help="runs at a time (each gets --threads)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--wall-slip", nargs="+", choices=["no_slip", "free_slip"], default=["no_slip"],
                        help="the plate's viscous condition; free_slip tests whether an under-resolved no-slip "
                             "layer in a film only a few particles thick slows the crown")
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "validation", "crown"))
    parser.add_argument("--air-comparison", action="store_true",
                        help="instead: each case free surface, free surface at sigma / 1.18 and in air, side by side "
                             "(crown_air_comparison.csv)")
    parser.add_argument("--compare-from", type=float, default=FIT_WINDOW[0],
                        help="with --air-comparison: the start of the compared window, in tU/D")
    parser.add_argument("--check-scaling", type=float, metavar="TOL",
                        help="fail unless every run stands a crown and C(H1)/C(H2) is within TOL of (H1/H2)^(-1/4) "
                             "(the reduced test in the default suite: R/dx = 8, 0.15; the full case's criterion is 0.10)")
    parser.add_argument("--check-exponent", type=float, metavar="TOL",
                        help="fail unless every film's n is within TOL of 0.5 (the full case's criterion is 0.05)")
    parser.add_argument("--no-plots", action="store_true", help="CSV only (the test suite's reduced runs)")
    args = parser.parse_args()
    if args.air_comparison:
        air_comparison(args)
        return

    jobs, keys = [], []
    for slip in args.wall_slip:
        for n in args.resolutions:
            for film in args.films:
                suffix = "" if slip == "no_slip" else f"_{slip}"
                directory = os.path.join(args.out, f"R{n:g}_H{film:g}_We{args.weber:g}{suffix}")
                jobs.append((scene(args.weber, film, n, args.end, args.snapshots, slip), directory))
                keys.append((film, n, slip, directory))
    print(f"crown: {len(jobs)} runs, {args.jobs} at a time, {args.threads} threads each", flush=True)
    records = run_all(jobs, args.jobs, args.threads)
    fits, histories = [], []
    for (film, n, slip, directory), record in zip(keys, records):
        if record["returncode"] != 0:
            print(f"  H/D {film:g}, R/dx {n:g}, {slip}: failed: {record['message']}")
            continue
        fit, rows = analyse(record, directory, args.weber, film, n, slip)
        fits.append(fit)
        histories.extend(rows)
        print(f"  H/D {film:g}, R/dx {n:g}, {slip}: C = {fit['C']} (Yarin-Weiss {fit['yarin_weiss_C']}), n = {fit['n']} "
              f"(one sigma {fit['n_low']}-{fit['n_high']}), "
              f"t0 = {fit['t0']}, {fit['wall_seconds']} s")
        print("    n with the foot at " + ", ".join(f"{t:g} H: {fit[f'n_at_{t:g}H']}" for t in FOOT_THRESHOLDS_REPORTED)
              + f" (judged: {FOOT_THRESHOLD:g} H)")
    failed = len(fits) < len(keys)
    if not fits:
        report_check(["no run completed"], args)
        return
    # The film-thickness scaling: C(H1)/C(H2) against (H1/H2)^(-1/4), per resolution.
    for n, slip in sorted({(f["particles_per_radius"], f["wall_slip"]) for f in fits}):
        mine = sorted((f for f in fits if f["particles_per_radius"] == n and f["wall_slip"] == slip), key=lambda f: f["film"])
        for a, b in zip(mine, mine[1:]):
            measured, expected = a["C"] / b["C"], (a["film"] / b["film"]) ** -0.25
            print(f"  R/dx {n:g}, {slip}: C({a['film']:g})/C({b['film']:g}) = {measured:.4f}, (H ratio)^(-1/4) = {expected:.4f}, "
                  f"off by {100 * (measured / expected - 1):+.1f} %")
            for f in (a, b):
                f[f"C_ratio_{a['film']:g}_{b['film']:g}"] = round(measured, 4)
                f[f"expected_ratio_{a['film']:g}_{b['film']:g}"] = round(expected, 4)
    write_rows(os.path.join(args.out, "crown_fits.csv"), fits)
    write_rows(os.path.join(args.out, "crown_radius.csv"), histories)
    failures = check(fits, args.check_scaling, args.check_exponent) + (["a run failed"] if failed else [])
    if args.no_plots:
        return report_check(failures, args)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for f in fits:
        pts = [(h["tU_over_D"], h["rc_over_D"]) for h in histories
               if h["film"] == f["film"] and h["particles_per_radius"] == f["particles_per_radius"]
               and h["wall_slip"] == f["wall_slip"] and math.isfinite(h["rc_over_D"])]
        line, = ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", ms=3,
                        label=f"H/D = {f['film']:g}, R/dx = {f['particles_per_radius']:g}, {f['wall_slip'].replace('_', '-')}: C = {f['C']:.2f}, n = {f['n']:.2f}")
        ts = [f["t0"] + 0.01 + k * (FIT_WINDOW[1] - f["t0"]) / 50 for k in range(51)]
        if math.isfinite(f["C"]):
            ax.plot(ts, [f["C"] * (s - f["t0"]) ** f["n"] for s in ts], "-", color=line.get_color(), lw=1)
            ax.plot(ts, [f["yarin_weiss_C"] * max(s, 0) ** 0.5 for s in ts], ":", color=line.get_color(), lw=1)
    for edge in FIT_WINDOW:
        ax.axvline(edge, color="0.7", lw=0.6)
    ax.set(xlabel="t U / D", ylabel="r_c / D", title=f"Crown base radius, We = {args.weber:g} (dotted: Yarin–Weiss)")
    ax.legend(fontsize=7)
    save(fig, os.path.join(args.out, "crown_radius.png"))
    shapes(args.out, keys[0][3], fits[0], args.weber)
    report_check(failures, args)


def check(fits, scaling_tolerance, exponent_tolerance):
    """The reduced test's criteria (--check-scaling, --check-exponent): what fails, as messages."""
    failures = []
    checking = scaling_tolerance is not None or exponent_tolerance is not None
    for f in fits if checking else []:
        where = f"H/D {f['film']:g}, R/dx {f['particles_per_radius']:g}"
        if not (math.isfinite(f["C"]) and math.isfinite(f["n"])):
            failures.append(f"{where}: no crown base to fit over tU/D {FIT_WINDOW[0]:g}-{FIT_WINDOW[1]:g}")
        elif exponent_tolerance is not None and abs(f["n"] - 0.5) > exponent_tolerance:
            failures.append(f"{where}: n = {f['n']} outside 0.5 +- {exponent_tolerance:g}")
    if scaling_tolerance is not None:
        # Each pair's ratio is stored on both of its films' fits: judged once per resolution and pair.
        ratios = {(f["particles_per_radius"], k): (f[k], f["expected_ratio_" + k[len("C_ratio_"):]])
                  for f in fits for k in f if k.startswith("C_ratio_")}
        if not ratios:
            failures.append("the film scaling needs two films at one resolution")
        for (per_radius, key), (measured, expected) in sorted(ratios.items()):
            if abs(measured / expected - 1) > scaling_tolerance:
                failures.append(f"R/dx {per_radius:g}: {key} = {measured} against {expected} (+- {100 * scaling_tolerance:g} %)")
    return failures


def report_check(failures, args):
    if args.check_scaling is None and args.check_exponent is None:
        return
    for message in failures:
        print("CHECK FAILED: " + message)
    if failures:
        sys.exit(1)
    print("check passed")


def shapes(out, directory, fit, weber):
    """The paper's Fig. 6a: the crown at several times, as the slice of particles next to y = 0."""
    import h5py

    dx = 0.5 * DIAMETER / fit["particles_per_radius"]
    U = impact_speed(weber, DIAMETER)
    with h5py.File(os.path.join(directory, "crown.h5"), "r") as f:
        steps = sorted(f.keys())
        picks = [steps[k] for k in sorted({0, len(steps) // 4, len(steps) // 2, 3 * len(steps) // 4, len(steps) - 1})]
        fig, axes = plt.subplots(len(picks), 1, figsize=(7, 1.6 * len(picks)), sharex=True)
        for ax, step in zip(axes, picks):
            x = f[step]["fluid"]["position"][:]
            t = float(f[step].attrs["time"])
            cut = x[(x[:, 1] > 0) & (x[:, 1] < dx) & (x[:, 0] > 0)]
            for sign in (1, -1):
                ax.plot(sign * cut[:, 0] / DIAMETER, cut[:, 2] / DIAMETER, ".", ms=1, color="tab:blue")
            ax.set_aspect("equal")
            ax.set_title(f"tU/D = {t * U / DIAMETER:.2f}", fontsize=8)
            ax.tick_params(labelsize=7)
        axes[-1].set_xlabel("x / D")
    save(fig, os.path.join(out, "crown_shapes.png"))


if __name__ == "__main__":
    main()
