#!/usr/bin/python3
"""Validation case 4: the static cases in the validation report, each at several
resolutions with its wall time, so that they get the speed-against-accuracy chart the dynamic cases
have. The harnesses and measurements are the (tests/validation/static_droplet.hpp and
sessile_drop.hpp), run one per call by the static_droplet_scan and contact_angle_scan programs.

Case `laplace` (paper Fig. 2): a water drop of R = 1 mm at rest, gravity off, a 3D octant, 24 ms
(velocities damped over the first 4 ms). Error: |sigma_eff / sigma - 1|, sigma_eff from the interior
mechanical pressure (EOS plus the pair virial) against Laplace 2 sigma / R. Models: the free surface
with continuity density (the set-up whose lambda_eff the flat slab calibrates), the free surface with
summation density (what scene files use: its sigma_eff is about 1.18 sigma without a calibration), and
in air at density ratio 1000 (the seed's case; the gas's sound speed sets the step, so it is run at
the coarser resolutions only). Variants at one resolution: the pairwise cutoff H_pf at 3.5 and 5 dx
(the continuum lambda there, which is what a user choosing that cutoff gets). With `--cutoff
half-radius` the summation model also runs at H_pf = R/2 (at least 4 dx), the cutoff whose lambda_eff
the wide-cutoff slab calibrates (1.008 at 8 dx).

Case `contact_angles` (paper Fig. 3): quarter drops of R0 = 1 mm started as a sphere touching a flat
wall of target angle 30, 60, 90, 120, 150 deg, gravity off, 30 ms (30 deg: 60 ms, 120 ms above
R0/dx = 10, as the validation test). Angle: the sphere fit for theta0 >= 60 deg, volume and footprint
for 30 deg. Error: |theta - theta0| / theta0, mean and worst of the five. The cutoff: `--cutoff 4dx`
(default, the scene files' default) or `half-radius`, H_pf = R0/2 but at least 4 dx, which the
full-resolution tests use at R0/dx = 16 (8 dx; the packing's yield holds drops short of their
angles when R0/H_pf is larger); its runs and outputs carry `_half_radius` (contact_angles_half_radius/,
static_contact_angles_half_radius.csv, ...), beside the default's. Each row also gives the equimolar
angle, the one that goes with the equimolar base.

Usage: scripts/validation/static.py [--case laplace|contact_angles|all] [--resolutions ...]
       [--air-resolutions ...] [--cutoff 4dx|half-radius] [--jobs 2] [--out out/validation/static]
Writes DIR/static_laplace.csv, DIR/static_laplace_speed_accuracy.png, DIR/static_pressure_profile.png,
DIR/static_contact_angles.csv, DIR/static_contact_angles_speed_accuracy.png and
DIR/static_contact_angles_R<n>.png (the drops at the finest resolution).
"""
import argparse
import os
import subprocess

from common import ROOT, run_programs, speed_accuracy_chart, write_rows

LAPLACE_END = 0.024  # [s], as tests/validation/static_droplet_test.cpp
ANGLES = (30, 60, 90, 120, 150)
LAPLACE_MODELS = {  # name -> (static_droplet_scan arguments after DIM R/dx END_TIME, label)
    "continuity": ([0, "eq4", 1, 4, "continuity"], "free surface, continuity (calibrated λ_eff)"),
    "summation": ([0, "eq4", 1, 4, "summation"], "free surface, summation (scene files)"),
    "air1000": ([1000, "eq4", 1, 4, "continuity"], "in air, ρ_l/ρ_g = 1000"),
    "cutoff3.5": ([0, "eq4", 1, 3.5, "continuity"], "free surface, continuity, H_pf = 3.5 dx"),
    "cutoff5": ([0, "eq4", 1, 5, "continuity"], "free surface, continuity, H_pf = 5 dx"),
}


def cutoff_over_dx(rule, per_radius):
    """H_pf / dx for R/dx = per_radius under --cutoff: the default 4 dx, or R/2 but at least 4 dx."""
    return 4.0 if rule == "4dx" else max(4.0, per_radius / 2)


def half_radius_summation(per_radius):
    """static_droplet_scan arguments of the summation model with H_pf = R/2 (at least 4 dx)."""
    return [0, "eq4", 1, cutoff_over_dx("half-radius", per_radius), "summation"]


def program(name, variable):
    return os.environ.get(variable, os.path.join(ROOT, "build", "release", "tests", name))


def number(row, key):
    value = row.get(key)
    return float(value) if value not in (None, "") else float("nan")


def sessile_end_time(theta, per_radius):
    """The validation test's end time: the flat 30 deg cap needs longer to spread."""
    return (0.12 if per_radius > 10 else 0.06) if theta < 45 else 0.03


def laplace(args):
    models = dict(LAPLACE_MODELS)
    if args.cutoff == "half-radius":
        models["summation_half_radius"] = (half_radius_summation, "free surface, summation, H_pf = R/2")
    jobs, keys = [], []
    for model, (rest, _) in models.items():
        resolutions = {"air1000": args.air_resolutions, "cutoff3.5": [args.variant_resolution],
                       "cutoff5": [args.variant_resolution],
                       # at H_pf = 4 dx it is the summation model itself
                       "summation_half_radius": [n for n in args.resolutions if cutoff_over_dx("half-radius", n) > 4]
                       }.get(model, args.resolutions)
        for n in resolutions:
            directory = os.path.join(args.out, "laplace", f"{model}_R{n:g}")
            tail = rest(n) if callable(rest) else rest
            arguments = [3, n, LAPLACE_END, *tail]
            if model == "continuity" and n == max(args.resolutions):
                arguments.append(os.path.join(directory, "profile.csv"))
            jobs.append((arguments, directory))
            keys.append((model, n))
    print(f"static case laplace: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    rows = []
    for (model, n), record in zip(keys, run_programs(program("static_droplet_scan", "STATIC_DROPLET_SCAN"), jobs, args.jobs)):
        row = record["row"]
        ratio = number(row, "laplace_ratio")
        rows.append({"model": model, "particles_per_radius": n, "outcome": row.get("outcome", "failed"),
                     "sigma_eff_over_sigma": round(ratio, 4), "error": round(abs(ratio - 1), 4),
                     "relative_spread": round(number(row, "relative_spread"), 4),
                     "spurious_speed": round(number(row, "spurious_speed"), 4), "particles": row.get("particles", ""),
                     "steps": row.get("steps", ""), "wall_seconds": round(record["wall_seconds"], 1), "threads": 1})
    write_rows(os.path.join(args.out, "static_laplace.csv"), rows)
    points = [{"label": f"R/dx {r['particles_per_radius']:g}", "wall_seconds": r["wall_seconds"], "error": r["error"],
               "series": models[r["model"]][1]} for r in rows if r["outcome"] == "completed"]
    speed_accuracy_chart(points, os.path.join(args.out, "static_laplace_speed_accuracy.png"),
                         "Static droplet (3D octant): pressure jump against Laplace", "|σ_eff / σ − 1|")
    profile = os.path.join(args.out, "laplace", f"continuity_R{max(args.resolutions):g}", "profile.csv")
    if os.path.exists(profile):
        subprocess.run([os.path.join(ROOT, "scripts", "plot_pressure_profile.py"), profile,
                        os.path.join(args.out, "static_pressure_profile.png")], check=True)


def contact_angles(args):
    # The half-radius runs have their own directory and outputs, so that they do not replace the
    # default campaign's (which docs/validation.md's generated table reads).
    suffix = "" if args.cutoff == "4dx" else "_half_radius"
    jobs, keys = [], []
    for n in args.resolutions:
        for theta in ANGLES:
            directory = os.path.join(args.out, "contact_angles" + suffix, f"R{n:g}_{theta}")
            jobs.append(([theta, n, sessile_end_time(theta, n), os.path.join(directory, "profile.csv"),
                          cutoff_over_dx(args.cutoff, n)], directory))
            keys.append((n, theta))
    print(f"static case contact_angles: {len(jobs)} runs, {args.jobs} at a time", flush=True)
    rows, drops = [], {}
    for (n, theta), record in zip(keys, run_programs(program("contact_angle_scan", "CONTACT_ANGLE_SCAN"), jobs, args.jobs)):
        row = record["row"]
        flat = theta < 45
        angle = number(row, "volume_deg" if flat else "fit_deg")
        base = number(row, "base_radius_over_R0" if flat else "equimolar_base_radius_over_R0")
        target_base = number(row, "target_base_radius_over_R0")
        rows.append({"particles_per_radius": n, "cutoff_over_dx": cutoff_over_dx(args.cutoff, n), "theta0_deg": theta,
                     "outcome": row.get("outcome", "failed"),
                     "measured_by": "volume and footprint" if flat else "sphere fit", "angle_deg": round(angle, 2),
                     "angle_error_deg": round(angle - theta, 2),
                     "equimolar_angle_deg": round(number(row, "equimolar_deg"), 2),
                     "base_over_equilibrium": round(base / target_base, 4),
                     "max_speed_over_capillary": round(number(row, "max_speed_over_capillary"), 3),
                     "particles": row.get("particles", ""), "end_time_s": sessile_end_time(theta, n),
                     "wall_seconds": round(record["wall_seconds"], 1), "threads": 1})
        if row.get("outcome") == "completed":
            drops.setdefault(n, []).append(row)
    write_rows(os.path.join(args.out, f"static_contact_angles{suffix}.csv"), rows)
    points = []
    for n in args.resolutions:
        mine = [r for r in rows if r["particles_per_radius"] == n and r["outcome"] == "completed"]
        if len(mine) != len(ANGLES):
            continue
        errors = [abs(r["angle_error_deg"]) / r["theta0_deg"] for r in mine]
        seconds = sum(r["wall_seconds"] for r in mine)
        points.append({"label": f"R0/dx {n:g}", "wall_seconds": seconds, "error": sum(errors) / len(errors),
                       "series": "mean of the five walls"})
        points.append({"label": f"R0/dx {n:g}", "wall_seconds": seconds, "error": max(errors), "series": "worst of the five"})
    speed_accuracy_chart(points, os.path.join(args.out, f"static_contact_angles{suffix}_speed_accuracy.png"),
                         "Static contact angles, 30–150° (3D quarters" + (", H_pf = R0/2)" if suffix else ")"), "|θ − θ0| / θ0")
    if drops:
        # The drops at the finest resolution, as the validation test's figure (scripts/plot_contact_angles.py).
        finest = max(drops)
        table = os.path.join(args.out, f"contact_angles{suffix}_R{finest:g}.csv")
        columns = [c for c in drops[finest][0] if c not in ("outcome", "guard_bounces", "unstable_step", "message")]
        with open(table, "w") as f:
            f.write(",".join(columns) + "\n")
            for row in drops[finest]:
                f.write(",".join(os.path.relpath(row[c], args.out) if c == "profile_csv" else row[c] for c in columns) + "\n")
        subprocess.run([os.path.join(ROOT, "scripts", "plot_contact_angles.py"), table,
                        os.path.join(args.out, f"static_contact_angles{suffix}_R{finest:g}.png")], check=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--case", choices=["laplace", "contact_angles", "all"], default="all")
    parser.add_argument("--resolutions", type=float, nargs="+", default=[6, 8, 10, 12, 16])
    parser.add_argument("--air-resolutions", type=float, nargs="+", default=[6, 8, 10])
    parser.add_argument("--variant-resolution", type=float, default=10,
                        help="R/dx of the pairwise-cutoff variants of the Laplace case")
    parser.add_argument("--cutoff", choices=["4dx", "half-radius"], default="4dx",
                        help="pairwise cutoff H_pf of the contact angles (and an extra Laplace model)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "validation", "static"))
    args = parser.parse_args()
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    if args.case in ("laplace", "all"):
        laplace(args)
    if args.case in ("contact_angles", "all"):
        contact_angles(args)


if __name__ == "__main__":
    main()
