#!/usr/bin/python3
"""Writes docs/validation.md's generated tables from the campaign's CSVs (out/validation/...) and copies
its figures to docs/validation/. The prose of docs/validation.md lives in docs/validation.in.md; each
line `@@TABLE name@@` there is replaced by the table of that name, `@@FIGURE file@@` by the figure.

Usage: scripts/validation/report.py [--out out/validation]
"""
import argparse
import csv
import os
import shutil

from common import ROOT, speed_accuracy_chart, write_rows
from crown import FOOT_THRESHOLDS_REPORTED


def read(path):
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def markdown_table(rows, columns):
    """columns: (header, key or function of the row)."""
    head = "| " + " | ".join(h for h, _ in columns) + " |"
    rule = "|" + "|".join("---" for _ in columns) + "|"
    body = []
    for row in rows:
        cells = []
        for _, key in columns:
            cells.append(str(key(row) if callable(key) else row.get(key, "")))
        body.append("| " + " | ".join(cells) + " |")
    return "\n".join([head, rule, *body])


def spreading_table(out):
    rows = read(os.path.join(out, "spreading", "spreading_fits.csv"))
    if not rows:
        return "(not run yet: scripts/validation/spreading.py)"
    rows.sort(key=lambda r: (float(r["particles_per_radius"]), float(r["theta_deg"])))
    return markdown_table(rows, [("R/dx", "particles_per_radius"), ("θ0 [°]", "theta_deg"), ("α", "alpha"), ("C", "C"),
                                 ("fit points", "fit_points"), ("r/R at the end", "r_end_over_R"),
                                 ("fluid + wall particles", lambda r: f"{r['fluid_particles']} + {r['wall_particles']}"),
                                 ("wall time [s]", "wall_seconds"), ("threads", "threads")])


def impact_table(out, tag=""):
    rows = read(os.path.join(out, "impact", f"impact_fits{tag}.csv"))
    if not rows:
        return "(not run yet: scripts/validation/impact.py" + (" --air" if tag else "") + ")"
    rows.sort(key=lambda r: (float(r["particles_per_radius"]), float(r["theta_deg"]), float(r["weber"])))
    return markdown_table(rows, [("R/dx", "particles_per_radius"), ("θ0 [°]", "theta_deg"), ("We", "weber"), ("Re", "reynolds"),
                                 ("β_max wetted", "beta_max_wetted"), ("β_max lateral", "beta_max_lateral"),
                                 ("Pasandideh-Fard", "pasandideh_fard"), ("Laan", "laan"), ("0.9 We^¼", "clanet"),
                                 ("band ± 15 %", lambda r: f"{r['band_low']}–{r['band_high']}"),
                                 ("in band", lambda r: "yes" if r["in_band"] == "1" else "**no**"),
                                 ("rebound after [ms]", "rebound_ms"), ("wall time [s]", "wall_seconds")])


# The crown's runs: R/dx = 8 and 10 in crown/, 12, 16 and 20 each on their own (campaign.sh).
CROWN_RUNS = ("crown", "crown_R12", "crown_R16", "crown_R20")


def crown_rows(out):
    return [row for tag in CROWN_RUNS for row in read(os.path.join(out, tag, "crown_fits.csv")) or []]


def crown_speed_accuracy(out):
    """the speed-against-accuracy chart for the crown, over every resolution's fits (run apart,
    so drawn here): |n - 0.5| / 0.5 per film against that run's wall time, and the film scaling's
    error |C(0.2) / C(0.4) / 2^(1/4) - 1| against the two runs' summed wall time. Writes
    OUT/crown_speed_accuracy.csv and .png; returns whether there was anything to draw."""
    rows = [r for r in crown_rows(out) if r.get("wall_slip", "no_slip") == "no_slip"]
    if not rows:
        return False
    points, table = [], []
    for per_radius in sorted({float(r["particles_per_radius"]) for r in rows}):
        films = {float(r["film"]): r for r in rows if float(r["particles_per_radius"]) == per_radius}
        threads = max(int(r["threads"]) for r in films.values())
        label = f"R/dx {per_radius:g}" + (f" ({threads} threads)" if threads > 1 else "")
        for film, r in sorted(films.items()):
            error = abs(float(r["n"]) - 0.5) / 0.5
            points.append({"label": label, "wall_seconds": float(r["wall_seconds"]), "error": error,
                           "series": f"|n − 0.5| / 0.5, H/D = {film:g}"})
            table.append({"particles_per_radius": per_radius, "measure": f"n at H/D = {film:g}", "value": r["n"],
                          "error": round(error, 4), "wall_seconds": r["wall_seconds"], "threads": r["threads"]})
        if {0.2, 0.4} <= films.keys():
            ratio = float(films[0.2]["C"]) / float(films[0.4]["C"])
            error = abs(ratio / 2 ** 0.25 - 1)
            seconds = sum(float(films[f]["wall_seconds"]) for f in (0.2, 0.4))
            points.append({"label": label, "wall_seconds": seconds, "error": error,
                           "series": "|C(0.2) / C(0.4) / 2^¼ − 1|, both films"})
            table.append({"particles_per_radius": per_radius, "measure": "C(0.2) / C(0.4)", "value": round(ratio, 4),
                          "error": round(error, 4), "wall_seconds": round(seconds, 1), "threads": threads})
    write_rows(os.path.join(out, "crown_speed_accuracy.csv"), table)
    speed_accuracy_chart(points, os.path.join(out, "crown_speed_accuracy.png"),
                         "Crown on a film (We = 500): errors against the criteria", "relative error", criterion=0.1,
                         time_label="wall time of the run(s) [s] (one core each; R/dx = 20: two threads)")
    return True


def crown_table(out):
    rows = crown_rows(out)
    if not rows:
        return "(not run yet: scripts/validation/crown.py)"
    rows.sort(key=lambda r: (r.get("wall_slip", "no_slip"), float(r["particles_per_radius"]), float(r["film"])))
    return markdown_table(rows, [("R/dx", "particles_per_radius"), ("H/D", "film"), ("We", "weber"),
                                 ("plate", lambda r: r.get("wall_slip", "no_slip").replace("_", "-")), ("n", "n"),
                                 ("n, one σ", lambda r: f"{r['n_low']}–{r['n_high']}" if r.get("n_low") else "–"),
                                 ("n, foot at " + " / ".join(f"{t:g} H" for t in FOOT_THRESHOLDS_REPORTED),
                                  lambda r: " / ".join(r[f"n_at_{t:g}H"] for t in FOOT_THRESHOLDS_REPORTED)
                                  if r.get(f"n_at_{FOOT_THRESHOLDS_REPORTED[0]:g}H") else "–"),
                                 ("C", "C"),
                                 ("t0", "t0"), ("Yarin–Weiss C", "yarin_weiss_C"), ("C / Yarin–Weiss", "C_over_yarin_weiss"),
                                 ("wall time [s]", "wall_seconds"), ("threads", "threads")])


def static_laplace_table(out):
    rows = read(os.path.join(out, "static", "static_laplace.csv"))
    if not rows:
        return "(not run yet: scripts/validation/static.py --case laplace)"
    return markdown_table(rows, [("model", "model"), ("R/dx", "particles_per_radius"), ("outcome", "outcome"),
                                 ("σ_eff / σ", "sigma_eff_over_sigma"), ("error", "error"),
                                 ("interior spread", "relative_spread"), ("max \\|u\\| / √(σ/ρR)", "spurious_speed"),
                                 ("particles", "particles"), ("steps", "steps"), ("wall time [s]", "wall_seconds")])


def static_contact_angles_table(out, suffix=""):
    """The contact-angle campaign's table: the default cutoff, or H_pf = R0/2 with suffix "_half_radius"."""
    rows = read(os.path.join(out, "static", f"static_contact_angles{suffix}.csv"))
    if not rows:
        flag = " --cutoff half-radius" if suffix else ""
        return f"(not run yet: scripts/validation/static.py --case contact_angles{flag})"
    rows.sort(key=lambda r: (float(r["particles_per_radius"]), float(r["theta0_deg"])))
    return markdown_table(rows, [("R0/dx", "particles_per_radius"), ("H_pf/dx", lambda r: r.get("cutoff_over_dx") or "4"),
                                 ("θ0 [°]", "theta0_deg"), ("measured by", "measured_by"),
                                 ("θ [°]", "angle_deg"), ("θ − θ0 [°]", "angle_error_deg"),
                                 ("equimolar θ [°]", lambda r: r.get("equimolar_angle_deg") or "–"),
                                 ("base / equilibrium", "base_over_equilibrium"),
                                 ("max \\|u\\| late / √(σ/ρR0)", "max_speed_over_capillary"), ("particles", "particles"),
                                 ("to t [ms]", lambda r: f"{1000 * float(r['end_time_s']):g}"), ("wall time [s]", "wall_seconds")])


def variants_table(out):
    rows = read(os.path.join(out, "impact", "impact_variants.csv"))
    if not rows:
        return "(not run yet: scripts/validation/impact.py --variants)"
    return markdown_table(rows, [("variant", "variant"), ("θ0 [°]", "theta_deg"), ("We", "weber"), ("R/dx", "particles_per_radius"),
                                 ("β_max wetted", "beta_max_wetted"), ("error vs band centre", "relative_error_vs_band_centre"),
                                 ("rebound after [ms]", "rebound_ms"), ("wall time [s]", "wall_seconds"), ("outcome", "outcome")])


def stability_table(out, name, x, y):
    rows = read(os.path.join(out, "stability", f"{name}.csv"))
    if not rows:
        return f"(not run yet: scripts/validation/stability.py --map {name})"
    return markdown_table(rows, [(x, list(rows[0].keys())[0]), (y, list(rows[0].keys())[1]), ("class", "class"),
                                 ("β_max", "beta_max"), ("detail", "detail"), ("wall time [s]", "wall_seconds")])


def droplet_map_table(out, name, x, y):
    rows = read(os.path.join(out, "stability", f"{name}.csv"))
    if not rows:
        return f"(not run yet: scripts/validation/stability.py --map {name})"
    keys = list(rows[0].keys())
    columns = [(x, keys[0]), (y, keys[1])]
    if "cohesion_over_stiffness" in rows[0]:
        columns.append(("7.06 σ/H_pf over B", "cohesion_over_stiffness"))
    columns += [("class", "class"), ("Δp / Laplace", "laplace_ratio"), ("spurious speed / √(σ/ρR)", "spurious_speed"),
                ("closest liquid pair [dx]", "closest_liquid_pair_dx")]
    if "density_ratio" in rows[0]:
        columns.append(("worst gas |ρ/ρ0 − 1|", "worst_gas_density_error"))
    columns += [("detail", "detail"), ("wall time [s]", "wall_seconds")]
    return markdown_table(rows, columns)


def air_cost_columns(verdict, threads=False):
    """The last columns of every air comparison's table: particles, wall times, the cost ratio and the verdict."""
    return [("particles free / air", lambda r: f"{r['particles_free_surface']} / {r['particles_air']}"),
            ("wall time [s] free / air", lambda r: f"{r['wall_seconds_free_surface']} / {r['wall_seconds_air']}"),
            *([("threads", "threads")] if threads else []), ("cost ratio", "cost_ratio"),
            (verdict, lambda r: "yes" if r["air_changes_result"] == "1" else "no")]


def air_table(out):
    rows = read(os.path.join(out, "impact_air", "impact_air_comparison.csv"))
    if not rows:
        return "(not run yet: scripts/validation/impact.py --air-comparison)"
    return markdown_table(rows, [("θ0 [°]", "theta_deg"), ("We", "weber"), ("R/dx", "particles_per_radius"), ("to t/τ", "end_tau"),
                                 ("β_max free surface", "beta_max_free_surface"), ("β_max with air", "beta_max_air"),
                                 ("change", lambda r: f"{100 * float(r['beta_max_change']):+.1f} %"),
                                 ("t(β_max) [ms] free / air", lambda r: f"{r['t_beta_max_ms_free_surface']} / {r['t_beta_max_ms_air']}"),
                                 ("β_lat free / air", lambda r: f"{r['beta_lateral_free_surface']} / {r['beta_lateral_air']}"),
                                 *air_cost_columns("air changes β_max")])


def spreading_air_table(out):
    rows = read(os.path.join(out, "spreading_air", "spreading_air_comparison.csv"))
    if not rows:
        return "(not run yet: scripts/validation/spreading.py --air-comparison)"
    return markdown_table(rows, [("θ0 [°]", "theta_deg"), ("R/dx", "particles_per_radius"),
                                 ("α free / σ-matched / air", lambda r: f"{r['alpha_free_surface']} / {r['alpha_sigma_matched']} / {r['alpha_air']}"),
                                 ("α in air vs σ-matched", lambda r: f"{100 * float(r['alpha_change_vs_sigma_matched']):+.1f} %"),
                                 ("r/R at the end, free / σ-matched / air", lambda r: f"{r['r_end_free_surface']} / {r['r_end_sigma_matched']} / {r['r_end_air']}"),
                                 ("r(t) RMS, air vs free / vs σ-matched", lambda r: f"{100 * float(r['r_t_rms_air_vs_free']):.1f} / {100 * float(r['r_t_rms_air_vs_sigma_matched']):.1f} %"),
                                 *air_cost_columns("air changes the result")])


def crown_air_table(out):
    rows = read(os.path.join(out, "crown_air", "crown_air_comparison.csv"))
    if not rows:
        return "(not run yet: scripts/validation/crown.py --air-comparison)"
    return markdown_table(rows, [("H/D", "film"), ("R/dx", "particles_per_radius"), ("We", "weber"), ("to tU/D", "end_tU_over_D"),
                                 ("fit window", lambda r: f"{r['fit_from']}–{r['fit_to']}"),
                                 ("n free / σ-matched / air", lambda r: f"{r['n_free_surface']} / {r['n_sigma_matched']} / {r['n_air']}"),
                                 ("C free / σ-matched / air", lambda r: f"{r['C_free_surface']} / {r['C_sigma_matched']} / {r['C_air']}"),
                                 ("r_c(t) RMS, air vs free / vs σ-matched", lambda r: f"{100 * float(r['rc_rms_air_vs_free']):.1f} / {100 * float(r['rc_rms_air_vs_sigma_matched']):.1f} %"),
                                 *air_cost_columns("air changes the result", threads=True)])


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "validation"))
    args = parser.parse_args()
    tables = {"spreading": spreading_table(args.out), "impact": impact_table(args.out),
              "impact_air": impact_table(args.out, "_air"), "impact_full": impact_table(args.out, "_full"),
              "impact_variants": variants_table(args.out), "crown": crown_table(args.out),
              "static_laplace": static_laplace_table(args.out), "static_contact_angles": static_contact_angles_table(args.out),
              "static_contact_angles_half_radius": static_contact_angles_table(args.out, "_half_radius"),
              "stability_dt_resolution": stability_table(args.out, "dt_resolution", "R/dx", "Δt factor"),
              "stability_speed_layers": stability_table(args.out, "speed_layers", "wall layers", "U [m/s]"),
              "stability_density_formulation": droplet_map_table(args.out, "density_formulation", "ρ_l/ρ_g", "seed eq."),
              "stability_strength_cutoff": droplet_map_table(args.out, "strength_cutoff", "s / s_water", "H_pf / dx"),
              "impact_air_comparison": air_table(args.out), "spreading_air_comparison": spreading_air_table(args.out),
              "crown_air_comparison": crown_air_table(args.out)}
    crown_speed_accuracy(args.out)  # a figure over several runs' directories: drawn before it is copied
    figures = os.path.join(ROOT, "docs", "validation")
    os.makedirs(figures, exist_ok=True)
    lines = []
    with open(os.path.join(ROOT, "docs", "validation.in.md")) as f:
        for line in f:
            stripped = line.strip()
            if stripped.startswith("@@TABLE ") and stripped.endswith("@@"):
                lines.append(tables[stripped[8:-2]] + "\n")
            elif stripped.startswith("@@FIGURE ") and stripped.endswith("@@"):
                source = os.path.join(args.out, stripped[9:-2])
                name = stripped[9:-2].replace("/", "_")
                if os.path.exists(source):
                    shutil.copyfile(source, os.path.join(figures, name))
                    lines.append(f"![{name}](validation/{name})\n")
                else:
                    lines.append(f"(figure {stripped[9:-2]} not made yet)\n")
            else:
                lines.append(line)
    target = os.path.join(ROOT, "docs", "validation.md")
    with open(target, "w") as f:
        f.write("<!-- Generated by scripts/validation/report.py from docs/validation.in.md and out/validation: edit those. -->\n")
        f.writelines(lines)
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
