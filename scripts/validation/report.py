#!/usr/bin/python3
"""Writes docs/validation.md from docs/validation.in.md and the campaign's summary CSVs committed under
docs/validation/data/ (the same relative paths as in the campaign's out/validation/). Each line
`@@TABLE name@@` of the template is replaced by the table of that name, `@@FIGURE file@@` by a link to
the committed figure docs/validation/FILE (with / in FILE as _).

Usage:
  scripts/validation/report.py                                  # from the committed data, no campaign needed
  scripts/validation/report.py --from-campaign [out/validation]  # copy a campaign's results in first
  scripts/validation/report.py --output PATH                    # write PATH instead of docs/validation.md

With --from-campaign DIR it first draws the crown's speed-against-accuracy chart in DIR, copies each
summary CSV the template's tables read from DIR to docs/validation/data/ (only the columns the tables
read) and each figure to docs/validation/, then renders. A file the campaign does not hold keeps its
committed version (a campaign may rerun one case). Without it nothing is drawn or copied: the report
links the committed figures.
"""
import argparse
import csv
import os
import shutil

from common import ROOT, speed_accuracy_chart, write_rows
from crown import FOOT_THRESHOLDS_REPORTED
from report_template import markdown_table, read_csv, render, template_markers


DATA = os.path.join(ROOT, "docs", "validation", "data")
FIGURES = os.path.join(ROOT, "docs", "validation")

# The crown's runs: R/dx = 8 and 10 in crown/, 12, 16 and 20 each on their own (campaign.sh).
CROWN_RUNS = ("crown", "crown_R12", "crown_R16", "crown_R20")

# The columns each summary CSV keeps in docs/validation/data/: those its table reads (and, for the crown's
# fits, crown_speed_accuracy). Paths are relative to the campaign's directory and to DATA.
IMPACT_FIT_COLUMNS = ("weber", "theta_deg", "particles_per_radius", "reynolds", "beta_max_wetted", "beta_max_lateral",
                      "pasandideh_fard", "laan", "clanet", "band_low", "band_high", "in_band", "rebound_ms", "wall_seconds")
CROWN_FIT_COLUMNS = ("film", "weber", "particles_per_radius", "wall_slip", "C", "n", "n_low", "n_high", "t0", "yarin_weiss_C",
                     "C_over_yarin_weiss", "wall_seconds", "threads", *(f"n_at_{t:g}H" for t in FOOT_THRESHOLDS_REPORTED))
AIR_COST_COLUMNS = ("particles_free_surface", "particles_air", "wall_seconds_free_surface", "wall_seconds_air", "cost_ratio",
                    "air_changes_result")
CONTACT_ANGLE_COLUMNS = ("particles_per_radius", "cutoff_over_dx", "theta0_deg", "measured_by", "angle_deg", "angle_error_deg",
                         "equimolar_angle_deg", "base_over_equilibrium", "max_speed_over_capillary", "particles", "end_time_s",
                         "wall_seconds")
DROPLET_MAP_COLUMNS = ("class", "laplace_ratio", "spurious_speed", "closest_liquid_pair_dx", "detail", "wall_seconds")
COLUMNS = {
    "spreading/spreading_fits.csv": ("theta_deg", "particles_per_radius", "alpha", "C", "fit_points", "r_end_over_R",
                                     "fluid_particles", "wall_particles", "wall_seconds", "threads"),
    "spreading_air/spreading_air_comparison.csv": (
        "theta_deg", "particles_per_radius", "alpha_free_surface", "alpha_sigma_matched", "alpha_air",
        "alpha_change_vs_sigma_matched", "r_end_free_surface", "r_end_sigma_matched", "r_end_air", "r_t_rms_air_vs_free",
        "r_t_rms_air_vs_sigma_matched", *AIR_COST_COLUMNS),
    **{f"impact/impact_fits{tag}.csv": IMPACT_FIT_COLUMNS for tag in ("", "_air", "_full")},
    "impact/impact_variants.csv": ("variant", "weber", "theta_deg", "particles_per_radius", "beta_max_wetted",
                                   "relative_error_vs_band_centre", "rebound_ms", "wall_seconds", "outcome"),
    "impact_air/impact_air_comparison.csv": (
        "weber", "theta_deg", "particles_per_radius", "end_tau", "beta_max_free_surface", "beta_max_air", "beta_max_change",
        "t_beta_max_ms_free_surface", "t_beta_max_ms_air", "beta_lateral_free_surface", "beta_lateral_air", *AIR_COST_COLUMNS),
    **{f"{tag}/crown_fits.csv": CROWN_FIT_COLUMNS for tag in CROWN_RUNS},
    "crown_air/crown_air_comparison.csv": (
        "film", "particles_per_radius", "weber", "end_tU_over_D", "fit_from", "fit_to", "n_free_surface", "n_sigma_matched",
        "n_air", "C_free_surface", "C_sigma_matched", "C_air", "rc_rms_air_vs_free", "rc_rms_air_vs_sigma_matched",
        *AIR_COST_COLUMNS[:4], "threads", *AIR_COST_COLUMNS[4:]),
    "static/static_laplace.csv": ("model", "particles_per_radius", "outcome", "sigma_eff_over_sigma", "error", "relative_spread",
                                  "spurious_speed", "particles", "steps", "wall_seconds"),
    "static/static_contact_angles.csv": CONTACT_ANGLE_COLUMNS,
    "static/static_contact_angles_half_radius.csv": CONTACT_ANGLE_COLUMNS,
    "stability/dt_resolution.csv": ("particles_per_radius", "time_step_factor", "class", "beta_max", "detail", "wall_seconds"),
    "stability/speed_layers.csv": ("layers", "impact_speed_m_s", "class", "beta_max", "detail", "wall_seconds"),
    "stability/density_formulation.csv": ("density_ratio", "summation", *DROPLET_MAP_COLUMNS[:4], "worst_gas_density_error",
                                          *DROPLET_MAP_COLUMNS[4:]),
    "stability/strength_cutoff.csv": ("strength_factor", "pairwise_cutoff_dx", "cohesion_over_stiffness", *DROPLET_MAP_COLUMNS),
}


def copy_summary(campaign, relative):
    """Copies CAMPAIGN/RELATIVE to DATA/RELATIVE with only the columns the report reads (those the file has,
    in COLUMNS' order). Returns whether the campaign held the file."""
    source = os.path.join(campaign, relative)
    if not os.path.exists(source):
        return False
    with open(source, newline="") as f:
        reader = csv.DictReader(f)
        columns = [c for c in COLUMNS[relative] if c in (reader.fieldnames or ())]
        rows = list(reader)
    target = os.path.join(DATA, relative)
    os.makedirs(os.path.dirname(target), exist_ok=True)
    with open(target, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore", restval="", lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    return True


def spreading_table(data):
    rows = read_csv(os.path.join(data, "spreading", "spreading_fits.csv"))
    if not rows:
        return "(not run yet: scripts/validation/spreading.py)"
    rows.sort(key=lambda r: (float(r["particles_per_radius"]), float(r["theta_deg"])))
    return markdown_table(rows, [("R/dx", "particles_per_radius"), ("θ0 [°]", "theta_deg"), ("α", "alpha"), ("C", "C"),
                                 ("fit points", "fit_points"), ("r/R at the end", "r_end_over_R"),
                                 ("fluid + wall particles", lambda r: f"{r['fluid_particles']} + {r['wall_particles']}"),
                                 ("wall time [s]", "wall_seconds"), ("threads", "threads")])


def impact_table(data, tag=""):
    rows = read_csv(os.path.join(data, "impact", f"impact_fits{tag}.csv"))
    if not rows:
        return "(not run yet: scripts/validation/impact.py" + (" --air" if tag else "") + ")"
    rows.sort(key=lambda r: (float(r["particles_per_radius"]), float(r["theta_deg"]), float(r["weber"])))
    return markdown_table(rows, [("R/dx", "particles_per_radius"), ("θ0 [°]", "theta_deg"), ("We", "weber"), ("Re", "reynolds"),
                                 ("β_max wetted", "beta_max_wetted"), ("β_max lateral", "beta_max_lateral"),
                                 ("Pasandideh-Fard", "pasandideh_fard"), ("Laan", "laan"), ("0.9 We^¼", "clanet"),
                                 ("band ± 15 %", lambda r: f"{r['band_low']}–{r['band_high']}"),
                                 ("in band", lambda r: "yes" if r["in_band"] == "1" else "**no**"),
                                 ("rebound after [ms]", "rebound_ms"), ("wall time [s]", "wall_seconds")])


def crown_rows(directory):
    return [row for tag in CROWN_RUNS for row in read_csv(os.path.join(directory, tag, "crown_fits.csv")) or []]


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


def crown_table(data):
    rows = crown_rows(data)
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


def static_laplace_table(data):
    rows = read_csv(os.path.join(data, "static", "static_laplace.csv"))
    if not rows:
        return "(not run yet: scripts/validation/static.py --case laplace)"
    return markdown_table(rows, [("model", "model"), ("R/dx", "particles_per_radius"), ("outcome", "outcome"),
                                 ("σ_eff / σ", "sigma_eff_over_sigma"), ("error", "error"),
                                 ("interior spread", "relative_spread"), ("max \\|u\\| / √(σ/ρR)", "spurious_speed"),
                                 ("particles", "particles"), ("steps", "steps"), ("wall time [s]", "wall_seconds")])


def static_contact_angles_table(data, suffix=""):
    """The contact-angle campaign's table: the default cutoff, or H_pf = R0/2 with suffix "_half_radius"."""
    rows = read_csv(os.path.join(data, "static", f"static_contact_angles{suffix}.csv"))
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


def variants_table(data):
    rows = read_csv(os.path.join(data, "impact", "impact_variants.csv"))
    if not rows:
        return "(not run yet: scripts/validation/impact.py --variants)"
    return markdown_table(rows, [("variant", "variant"), ("θ0 [°]", "theta_deg"), ("We", "weber"), ("R/dx", "particles_per_radius"),
                                 ("β_max wetted", "beta_max_wetted"), ("error vs band centre", "relative_error_vs_band_centre"),
                                 ("rebound after [ms]", "rebound_ms"), ("wall time [s]", "wall_seconds"), ("outcome", "outcome")])


def stability_table(data, name, x, y):
    """x, y: (header, column) of the map's two axes."""
    rows = read_csv(os.path.join(data, "stability", f"{name}.csv"))
    if not rows:
        return f"(not run yet: scripts/validation/stability.py --map {name})"
    return markdown_table(rows, [x, y, ("class", "class"), ("β_max", "beta_max"), ("detail", "detail"),
                                 ("wall time [s]", "wall_seconds")])


def droplet_map_table(data, name, x, y):
    """x, y: (header, column) of the map's two axes."""
    rows = read_csv(os.path.join(data, "stability", f"{name}.csv"))
    if not rows:
        return f"(not run yet: scripts/validation/stability.py --map {name})"
    columns = [x, y]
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


def air_table(data):
    rows = read_csv(os.path.join(data, "impact_air", "impact_air_comparison.csv"))
    if not rows:
        return "(not run yet: scripts/validation/impact.py --air-comparison)"
    return markdown_table(rows, [("θ0 [°]", "theta_deg"), ("We", "weber"), ("R/dx", "particles_per_radius"), ("to t/τ", "end_tau"),
                                 ("β_max free surface", "beta_max_free_surface"), ("β_max with air", "beta_max_air"),
                                 ("change", lambda r: f"{100 * float(r['beta_max_change']):+.1f} %"),
                                 ("t(β_max) [ms] free / air", lambda r: f"{r['t_beta_max_ms_free_surface']} / {r['t_beta_max_ms_air']}"),
                                 ("β_lat free / air", lambda r: f"{r['beta_lateral_free_surface']} / {r['beta_lateral_air']}"),
                                 *air_cost_columns("air changes β_max")])


def spreading_air_table(data):
    rows = read_csv(os.path.join(data, "spreading_air", "spreading_air_comparison.csv"))
    if not rows:
        return "(not run yet: scripts/validation/spreading.py --air-comparison)"
    return markdown_table(rows, [("θ0 [°]", "theta_deg"), ("R/dx", "particles_per_radius"),
                                 ("α free / σ-matched / air", lambda r: f"{r['alpha_free_surface']} / {r['alpha_sigma_matched']} / {r['alpha_air']}"),
                                 ("α in air vs σ-matched", lambda r: f"{100 * float(r['alpha_change_vs_sigma_matched']):+.1f} %"),
                                 ("r/R at the end, free / σ-matched / air", lambda r: f"{r['r_end_free_surface']} / {r['r_end_sigma_matched']} / {r['r_end_air']}"),
                                 ("r(t) RMS, air vs free / vs σ-matched", lambda r: f"{100 * float(r['r_t_rms_air_vs_free']):.1f} / {100 * float(r['r_t_rms_air_vs_sigma_matched']):.1f} %"),
                                 *air_cost_columns("air changes the result")])


def crown_air_table(data):
    rows = read_csv(os.path.join(data, "crown_air", "crown_air_comparison.csv"))
    if not rows:
        return "(not run yet: scripts/validation/crown.py --air-comparison)"
    return markdown_table(rows, [("H/D", "film"), ("R/dx", "particles_per_radius"), ("We", "weber"), ("to tU/D", "end_tU_over_D"),
                                 ("fit window", lambda r: f"{r['fit_from']}–{r['fit_to']}"),
                                 ("n free / σ-matched / air", lambda r: f"{r['n_free_surface']} / {r['n_sigma_matched']} / {r['n_air']}"),
                                 ("C free / σ-matched / air", lambda r: f"{r['C_free_surface']} / {r['C_sigma_matched']} / {r['C_air']}"),
                                 ("r_c(t) RMS, air vs free / vs σ-matched", lambda r: f"{100 * float(r['rc_rms_air_vs_free']):.1f} / {100 * float(r['rc_rms_air_vs_sigma_matched']):.1f} %"),
                                 *air_cost_columns("air changes the result", threads=True)])


# name -> (the table from a data directory, the summary CSVs it reads, relative to that directory).
TABLES = {
    "spreading": (spreading_table, ["spreading/spreading_fits.csv"]),
    "spreading_air_comparison": (spreading_air_table, ["spreading_air/spreading_air_comparison.csv"]),
    "impact": (impact_table, ["impact/impact_fits.csv"]),
    "impact_air": (lambda data: impact_table(data, "_air"), ["impact/impact_fits_air.csv"]),
    "impact_full": (lambda data: impact_table(data, "_full"), ["impact/impact_fits_full.csv"]),
    "impact_variants": (variants_table, ["impact/impact_variants.csv"]),
    "impact_air_comparison": (air_table, ["impact_air/impact_air_comparison.csv"]),
    "crown": (crown_table, [f"{tag}/crown_fits.csv" for tag in CROWN_RUNS]),
    "crown_air_comparison": (crown_air_table, ["crown_air/crown_air_comparison.csv"]),
    "static_laplace": (static_laplace_table, ["static/static_laplace.csv"]),
    "static_contact_angles": (static_contact_angles_table, ["static/static_contact_angles.csv"]),
    "static_contact_angles_half_radius": (lambda data: static_contact_angles_table(data, "_half_radius"),
                                          ["static/static_contact_angles_half_radius.csv"]),
    "stability_dt_resolution": (lambda data: stability_table(data, "dt_resolution", ("R/dx", "particles_per_radius"),
                                                             ("Δt factor", "time_step_factor")), ["stability/dt_resolution.csv"]),
    "stability_speed_layers": (lambda data: stability_table(data, "speed_layers", ("wall layers", "layers"),
                                                            ("U [m/s]", "impact_speed_m_s")), ["stability/speed_layers.csv"]),
    "stability_density_formulation": (lambda data: droplet_map_table(data, "density_formulation", ("ρ_l/ρ_g", "density_ratio"),
                                                                     ("seed eq.", "summation")),
                                      ["stability/density_formulation.csv"]),
    "stability_strength_cutoff": (lambda data: droplet_map_table(data, "strength_cutoff", ("s / s_water", "strength_factor"),
                                                                 ("H_pf / dx", "pairwise_cutoff_dx")),
                                  ["stability/strength_cutoff.csv"]),
}


def from_campaign(campaign, tables, figures):
    """Copies the campaign's summary CSVs (the columns the tables read) to DATA and its figures to FIGURES."""
    crown_speed_accuracy(campaign)  # a figure over several runs' directories: drawn before it is copied
    kept = []
    for relative in sorted({source for name in tables for source in TABLES[name][1]}):
        if not copy_summary(campaign, relative):
            kept.append(relative)
    os.makedirs(FIGURES, exist_ok=True)
    for figure in figures:
        source = os.path.join(campaign, figure)
        if os.path.exists(source):
            shutil.copyfile(source, os.path.join(FIGURES, figure.replace("/", "_")))
        else:
            kept.append(figure)
    if kept:
        print(f"not in {campaign}, kept as committed: " + ", ".join(kept))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--from-campaign", nargs="?", const=os.path.join(ROOT, "out", "validation"), metavar="DIR",
                        help="copy the campaign's summary CSVs and figures from DIR (default out/validation) first")
    parser.add_argument("--output", default=os.path.join(ROOT, "docs", "validation.md"), metavar="PATH",
                        help="the report to write (default docs/validation.md)")
    args = parser.parse_args()
    with open(os.path.join(ROOT, "docs", "validation.in.md")) as f:
        template = f.readlines()
    table_names, figure_files = template_markers(template)
    if args.from_campaign:
        from_campaign(args.from_campaign, table_names, figure_files)
    tables = {name: TABLES[name][0](DATA) for name in table_names}

    def figure_line(figure):
        name = figure.replace("/", "_")
        if os.path.exists(os.path.join(FIGURES, name)):
            return f"![{name}](validation/{name})"
        return f"(figure {figure} not made yet)"

    lines = render(template, tables, figure_line)
    with open(args.output, "w") as f:
        f.write("<!-- Generated by scripts/validation/report.py from docs/validation.in.md and docs/validation/data/: "
                "edit those. -->\n")
        f.writelines(lines)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
