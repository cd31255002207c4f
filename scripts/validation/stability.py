#!/usr/bin/python3
"""Validation: where the methods fail: stability maps, each a grid of short runs classified automatically.

Map `dt_resolution`: the time-step factor (scene key resolution.time_step_factor, which scales all four
safety coefficients) against the resolution R/dx, on the low-We impact of case 2 (We = 20 onto a
120 deg wall, the quarter drop, free surface), run to 1.2 tau, past the maximum spread.

Map `speed_layers`: impact speed against the number of wall layers (leakage), a drop without cohesion
at a fixed c0 = 100 m/s (see speed_layers()).

Map `density_formulation`: the density ratio of liquid to gas (1 ... 1000) against the density
summation, seed eq. 4 (per-phase reference density) or eq. 3 (mass-weighted), on a static 2D droplet in
gas (a quarter, R/dx = 8, 24 ms; the harness of tests/validation/static_droplet.hpp through the
static_droplet_scan program). Map `strength_cutoff`: the pairwise strength s (as a multiple of water's,
so sigma scales with it, c0 = 15 m/s fixed) against the pairwise cutoff H_pf/dx, on the free-surface 3D
octant drop at R/dx = 8 for 8 ms (the reduced static case). Both are classified by the
droplet's pressure jump against Laplace (within 10 %, the tolerance at R/dx = 8):
- blew up: the solver's stability check stopped the run (its message is in the CSV), or a number in
  the result is not finite;
- clustered (strength_cutoff): two liquid particles came closer than 0.5 dx at some sample (the
  pairwise force's clustering, a tensile instability; the start is a lattice with a 0.1 dx jitter);
- inaccurate: (p_in - p_out) / (Laplace) outside 1 +- 0.10, or the spurious speed above the capillary
  speed sqrt(sigma / (rho R)); at H_pf other than 4 dx the continuum lambda is used (no measured
  lambda_eff there), which is what a user choosing that cutoff would get;
- stable: none of these.

The impact maps' runs are classified by the first rule that holds (docs/validation.md, "Stability maps"):
- blew up: pfsph stopped with an error (its stability check names the particle and the quantity:
  a non-finite value, a speed beyond the sound speed, a density far from the reference), or the
  series holds a non-finite number;
- leaked: some fluid particle went through the first wall layer at some sample (the series' particles_in_wall);
- inaccurate: beta_max (wetted) lies outside the Pasandideh-Fard-Laan band widened by 15 % (the validation's
  criterion), or differs by more than 5 % from the run with the smallest factor at that resolution;
- held by the guard (speed_layers only): no leak, but the no-penetration guard had to bounce particles
  back (the wall's pressure alone did not hold them; the count is in the CSV);
- stable: none of these.

Usage: scripts/validation/stability.py [--map dt_resolution] [--factors ...] [--resolutions ...]
       scripts/validation/stability.py --map density_formulation [--ratios 1 2 5 10 100 300 1000]
       scripts/validation/stability.py --map strength_cutoff [--strengths ...] [--cutoffs ...]
Writes DIR/MAP.csv and DIR/MAP.png.
"""
import argparse
import math
import os
import re

import matplotlib.pyplot as plt

import impact
from common import ROOT, capillary_time, read_series, run_all, run_programs, write_rows
from csv_figure import save

CLASSES = ["stable", "held by the guard", "inaccurate", "clustered", "leaked", "blew up"]
COLOURS = {"stable": "tab:green", "held by the guard": "yellowgreen", "inaccurate": "gold", "clustered": "tab:purple",
           "leaked": "tab:orange", "blew up": "tab:red"}
LEAKED = "plate/box:particles_in_wall"


def classify(record, reference_beta, band):
    """(class, beta_max, detail) of one run; reference_beta may be nan (no reference run)."""
    if record["returncode"] != 0:
        return "blew up", math.nan, record["message"]
    series = read_series(record["series"])
    if any(not math.isfinite(v) for column in series.values() for v in column):
        return "blew up", math.nan, "a non-finite number in the series"
    beta = max(series[impact.WETTED])
    if max(series[LEAKED]) > 0:
        return "leaked", beta, f"{max(series[LEAKED]):g} particles through the first wall layer"
    if not band[0] <= beta <= band[1]:
        return "inaccurate", beta, f"beta_max {beta:.3f} outside [{band[0]:.3f}, {band[1]:.3f}]"
    if math.isfinite(reference_beta) and abs(beta / reference_beta - 1) > 0.05:
        return "inaccurate", beta, f"beta_max {beta:.3f}, {100 * (beta / reference_beta - 1):+.1f} % from the smallest factor's"
    return "stable", beta, ""


def dt_resolution(args):
    weber, theta = 20.0, 120.0
    end_time = 1.2 * capillary_time(0.5 * impact.DIAMETER)
    jobs, keys = [], []
    for n in args.resolutions:
        for factor in args.factors:
            s = impact.scene(weber, theta, n, end_time, air=False)
            s["resolution"]["time_step_factor"] = factor
            # The series is what is classified: one snapshot at the end, and samples no closer than the
            # largest step (a step never passes a sample time, so end/400 capped factors above 3).
            s["output"].update({"interval": end_time, "series_interval": end_time / 60})
            jobs.append((s, os.path.join(args.out, "dt_resolution", f"R{n:g}_f{factor:g}")))
            keys.append((n, factor))
    print(f"stability map dt_resolution: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)
    pasandideh, laan, _, _ = impact.correlations(weber, theta)
    band = (0.85 * min(pasandideh, laan), 1.15 * max(pasandideh, laan))
    rows = []
    for n in args.resolutions:
        mine = [(f, r) for (m, f), r in zip(keys, records) if m == n]
        reference = math.nan
        for f, r in sorted(mine):
            if r["returncode"] == 0:
                reference = max(read_series(r["series"])[impact.WETTED])
                break
        for f, r in mine:
            cls, beta, detail = classify(r, reference, band)
            rows.append({"particles_per_radius": n, "time_step_factor": f, "class": cls,
                         "beta_max": round(beta, 4) if math.isfinite(beta) else "", "detail": detail,
                         "wall_seconds": round(r["wall_seconds"], 1)})
            print(f"  R/dx {n:g}, factor {f:g}: {cls} {detail}")
    write_rows(os.path.join(args.out, "dt_resolution.csv"), rows)
    draw(rows, "particles_per_radius", "time_step_factor", "R / dx", "time-step factor (× the default coefficients)",
         f"Δt against resolution: impact We = {weber:g}, θ0 = {theta:g}°", os.path.join(args.out, "dt_resolution.png"))


def bounces(record):
    """The no-penetration guard's bounces over the run, from pfsph's last report line (0 if none)."""
    log = os.path.join(os.path.dirname(record["scene"]), "pfsph.log")
    match = re.search(r"(\d+) put back out of a wall", open(log).read()) if os.path.exists(log) else None
    return int(match.group(1)) if match else 0


def speed_layers(args):
    """Impact speed against wall layers: a D = 2 mm water drop without cohesion (continuity density) at
    U onto the plate, R/dx = 8, c0 held at 100 m/s so that a faster impact works the wall harder (with
    c0 = 10 U every speed would give the same flow), to t = 2 D/U."""
    per_radius, sound_speed = 8.0, 100.0
    jobs, keys = [], []
    for layers in args.layers:
        for U in args.speeds:
            end_time = 2 * impact.DIAMETER / U
            s = impact.scene(20, 120, per_radius, end_time, air=False)
            s["fluids"][0].update({"surface_tension": 0.0, "sound_speed": sound_speed})
            s["bodies"][0]["velocity"] = [0.0, 0.0, -U]
            del s["walls"][0]["contact_angle"]
            s["walls"][0]["layers"] = layers
            s["output"].update({"interval": end_time, "series_interval": end_time / 100})
            jobs.append((s, os.path.join(args.out, "speed_layers", f"L{layers}_U{U:g}")))
            keys.append((layers, U))
    print(f"stability map speed_layers: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    records = run_all(jobs, args.jobs)
    rows = []
    for (layers, U), r in zip(keys, records):
        cls, detail, bounced = "stable", "", 0
        if r["returncode"] != 0:
            cls, detail = "blew up", r["message"]
        else:
            series = read_series(r["series"])
            bounced = bounces(r)
            if any(not math.isfinite(v) for column in series.values() for v in column):
                cls, detail = "blew up", "a non-finite number in the series"
            elif max(series[LEAKED]) > 0:
                cls, detail = "leaked", f"{max(series[LEAKED]):g} particles through the first wall layer"
            elif bounced > 0:
                cls, detail = "held by the guard", f"{bounced} bounces"
        rows.append({"layers": layers, "impact_speed_m_s": U, "mach": round(U / sound_speed, 3), "class": cls, "bounces": bounced,
                     "beta_max": "", "detail": detail, "wall_seconds": round(r["wall_seconds"], 1)})
        print(f"  {layers} layers, U = {U:g} m/s: {cls} {detail}")
    write_rows(os.path.join(args.out, "speed_layers.csv"), rows)
    draw(rows, "impact_speed_m_s", "layers", "impact speed U [m/s] (c0 = 100 m/s)", "wall layers",
         "Impact speed against wall layers (R/dx = 8, no cohesion)", os.path.join(args.out, "speed_layers.png"))


def scan_program():
    return os.environ.get("STATIC_DROPLET_SCAN", os.path.join(ROOT, "build", "release", "tests", "static_droplet_scan"))


def run_scans(jobs, workers):
    return run_programs(scan_program(), jobs, workers)


def classify_droplet(record, clustering=False):
    """(class, detail) of one static_droplet_scan run by the rules of the module's docstring."""
    row = record["row"]
    if record["returncode"] != 0 or not row:
        return "blew up", record["message"] or "the scan program failed"
    if row["outcome"] != "completed":
        return "blew up", row["message"]
    values = {k: float(row[k]) for k in ("laplace_ratio", "spurious_speed", "closest_liquid_pair_dx")}
    if not all(math.isfinite(v) for v in values.values()):
        return "blew up", "a non-finite number in the result"
    if clustering and values["closest_liquid_pair_dx"] < 0.5:
        return "clustered", f"closest liquid pair {values['closest_liquid_pair_dx']:.2f} dx"
    if abs(values["laplace_ratio"] - 1) > 0.10:
        return "inaccurate", f"pressure jump {values['laplace_ratio']:.3f} x Laplace"
    if values["spurious_speed"] > 1:
        return "inaccurate", f"spurious speed {values['spurious_speed']:.2f} x sqrt(sigma/(rho R))"
    return "stable", ""


def droplet_row(record, cls, detail):
    row = record["row"]
    number = lambda key: round(float(row[key]), 4) if row.get(key) not in (None, "") else ""
    return {"class": cls, "laplace_ratio": number("laplace_ratio"), "spurious_speed": number("spurious_speed"),
            "closest_liquid_pair_dx": number("closest_liquid_pair_dx"), "worst_gas_density_error": number("worst_gas_density_error"),
            "particles": row.get("particles", ""), "steps": row.get("steps", ""), "detail": detail,
            "wall_seconds": round(record["wall_seconds"], 1)}


def density_formulation(args):
    """Density ratio against density summation (eq. 4 vs eq. 3): a 2D quarter droplet in gas."""
    jobs, keys = [], []
    for summation in ("eq4", "eq3"):
        for ratio in args.ratios:
            jobs.append(([2, 8, 0.024, ratio, summation, 1, 4], os.path.join(args.out, "density_formulation", f"{summation}_ratio{ratio:g}")))
            keys.append((summation, ratio))
    print(f"stability map density_formulation: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    rows = []
    for (summation, ratio), record in zip(keys, run_scans(jobs, args.jobs)):
        cls, detail = classify_droplet(record)
        rows.append({"density_ratio": ratio, "summation": {"eq4": 4, "eq3": 3}[summation], **droplet_row(record, cls, detail)})
        print(f"  ratio {ratio:g}, {summation}: {cls} {detail}")
    write_rows(os.path.join(args.out, "density_formulation.csv"), rows)
    draw(rows, "density_ratio", "summation", "density ratio ρ_l / ρ_g", "density summation (seed eq.)",
         "Density ratio against formulation: 2D droplet in gas, R/dx = 8", os.path.join(args.out, "density_formulation.png"),
         value="laplace_ratio")


def strength_cutoff(args):
    """Pairwise strength against cutoff: the free-surface 3D octant droplet, c0 = 15 m/s."""
    dx = 1e-3 / 8
    stiffness = 1000 * 15.0**2 / 7  # B = rho c0^2 / gamma of the harness's water
    jobs, keys = [], []
    for cutoff in args.cutoffs:
        for strength in args.strengths:
            jobs.append(([3, 8, 0.008, 0, "eq4", strength, cutoff], os.path.join(args.out, "strength_cutoff", f"H{cutoff:g}_s{strength:g}")))
            keys.append((cutoff, strength))
    print(f"stability map strength_cutoff: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    rows = []
    for (cutoff, strength), record in zip(keys, run_scans(jobs, args.jobs)):
        cls, detail = classify_droplet(record, clustering=True)
        # The bulk pressure that balances the cohesion, 7.06 sigma / H_pf (PairForceLaw::virial), against B.
        cohesion = 7.06 * 0.0728 * strength / (cutoff * dx) / stiffness
        rows.append({"strength_factor": strength, "pairwise_cutoff_dx": cutoff, "cohesion_over_stiffness": round(cohesion, 4),
                     **droplet_row(record, cls, detail)})
        print(f"  H_pf {cutoff:g} dx, s x {strength:g}: {cls} {detail}")
    write_rows(os.path.join(args.out, "strength_cutoff.csv"), rows)
    draw(rows, "strength_factor", "pairwise_cutoff_dx", "s / s_water (σ scales with it; c0 = 15 m/s)", "H_pf / dx",
         "Pairwise strength against cutoff: 3D drop, R/dx = 8", os.path.join(args.out, "strength_cutoff.png"),
         value="laplace_ratio")


def draw(rows, xkey, ykey, xlabel, ylabel, title, path, value="beta_max"):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    xs = sorted({r[xkey] for r in rows})
    ys = sorted({r[ykey] for r in rows})
    for cls in CLASSES:
        pts = [r for r in rows if r["class"] == cls]
        if not pts:
            continue  # the legend lists what the map holds
        ax.scatter([xs.index(r[xkey]) for r in pts], [ys.index(r[ykey]) for r in pts], s=260, marker="s",
                   color=COLOURS[cls], label=cls, edgecolors="k", linewidths=0.5)
    for r in rows:
        if r.get(value, "") != "":
            ax.annotate(f"{r[value]:.2f}", (xs.index(r[xkey]), ys.index(r[ykey])), ha="center", va="center", fontsize=6)
    ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
    ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
    ax.set(xlabel=xlabel, ylabel=ylabel, xlim=(-0.6, len(xs) - 0.4), ylim=(-0.6, len(ys) - 0.4))
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1))
    fig.tight_layout()
    save(fig, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--map", choices=["dt_resolution", "speed_layers", "density_formulation", "strength_cutoff"],
                        default="dt_resolution")
    parser.add_argument("--ratios", type=float, nargs="+", default=[1, 2, 5, 10, 100, 300, 1000], help="rho_l / rho_g")
    parser.add_argument("--strengths", type=float, nargs="+", default=[0.25, 1, 4, 16, 64], help="s / s_water")
    parser.add_argument("--cutoffs", type=float, nargs="+", default=[2.5, 3, 3.5, 4, 5], help="H_pf / dx")
    parser.add_argument("--layers", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    parser.add_argument("--speeds", type=float, nargs="+", default=[3, 6, 12, 24, 48], help="m/s")
    parser.add_argument("--factors", type=float, nargs="+", default=[0.5, 1, 2, 3, 4])
    parser.add_argument("--resolutions", type=float, nargs="+", default=[4, 6, 8, 10, 12])
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "validation", "stability"))
    args = parser.parse_args()
    {"dt_resolution": dt_resolution, "speed_layers": speed_layers, "density_formulation": density_formulation,
     "strength_cutoff": strength_cutoff}[args.map](args)


if __name__ == "__main__":
    main()
