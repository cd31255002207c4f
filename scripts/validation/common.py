"""Shared plumbing of the validation campaign (docs/validation.md): write a scene variant,
run pfsph on it, read its time series, run many variants side by side on the machine's cores."""
import concurrent.futures
import csv
import hashlib
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))

import csv_figure  # noqa: E402  (sets the Agg backend before pyplot is imported)
import series_csv  # noqa: E402

WATER = {"density": 998.2, "surface_tension": 0.07274, "viscosity": 1.002e-3}  # preset water_20C


# sigma_eff / sigma of free-surface static droplets (docs/ARCHITECTURE.md, "Surface tension"): the
# free-surface set-up has no measured lambda_eff (summation density never settles on a slab), while the
# liquid in gas is calibrated.
FREE_SURFACE_SIGMA_RATIO = 1.18


def sigma_matched(scene):
    """The free surface at sigma / 1.18, the free-surface set-up's own effective sigma: beside a run in
    air it tells the air's effect from that of the two set-ups' different effective sigma."""
    scene["fluids"][0]["surface_tension"] = WATER["surface_tension"] / FREE_SURFACE_SIGMA_RATIO
    return scene


def in_air(scene, span, dx, overhang):
    """Fills the scene's domain with air at 20 C (water/air, density ratio 830). The gas is held in by
    the domain's faces, which pfsph moves to the lattice: the far x and y faces are rounded to it here,
    and the plate (the first wall) is taken `overhang` through them, so no gas gets under it."""
    scene["gas"] = {"preset": "air_20C"}
    scene["domain"]["upper"][:2] = [math.ceil(span / dx - 1e-9) * dx] * 2
    scene["walls"][0]["box"]["upper"][:2] = [span + overhang] * 2
    return scene


# The models an air comparison runs: name -> (with air, change to the scene, directory suffix, line
# style, label). Air is said to change a result where the run in air differs from the sigma-matched
# free surface by more than 5 % (the finer of the error levels).
AIR_MODELS = {
    "free": (False, lambda s: s, "", "--", "free surface"),
    "matched": (False, sigma_matched, "_sigma_matched", ":", f"free surface, σ / {FREE_SURFACE_SIGMA_RATIO:g}"),
    "air": (True, lambda s: s, "_air", "-", "with air"),
}


def pfsph_program():
    return os.environ.get("PFSPH", os.path.join(ROOT, "build", "release", "apps", "pfsph"))


_hashes = {}


def program_hash(path):
    """SHA-256 of the pfsph program's bytes (first 16 hex digits): a stored run is reused only for the
    same program, so a rebuild with different code reruns the campaign."""
    if path not in _hashes:
        digest = hashlib.sha256()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                digest.update(block)
        _hashes[path] = digest.hexdigest()[:16]
    return _hashes[path]


def capillary_time(radius, liquid=WATER):
    """tau = sqrt(rho R^3 / sigma), the inertial-capillary time (Bird et al. 2008)."""
    return math.sqrt(liquid["density"] * radius**3 / liquid["surface_tension"])


def run_scene(scene, directory, threads=1, extra_args=()):
    """Writes `scene` (a dict) to DIRECTORY/scene.yaml and runs pfsph on it with `threads` OpenMP
    threads. Returns a record with the wall time, the series path and the outcome. A run that is already
    complete (its record exists for the same scene text and the same pfsph program) is not repeated:
    a campaign can be resumed."""
    directory = os.path.abspath(directory)  # the scene text holds it: one spelling per run
    os.makedirs(directory, exist_ok=True)
    scene = dict(scene)
    scene["output"] = dict(scene["output"], directory=directory)
    text = json.dumps(scene, indent=1) + "\n"  # JSON is YAML (1.2): no YAML writer needed
    scene_path = os.path.join(directory, "scene.yaml")
    record_path = os.path.join(directory, "run.json")
    program = pfsph_program()
    program_stamp = program_hash(program)
    if os.path.exists(record_path) and os.path.exists(scene_path):
        with open(scene_path) as f, open(record_path) as r:
            if f.read() == text:
                record = json.load(r)
                if (record.get("returncode") == 0 and record.get("program") == program_stamp and
                        os.path.exists(record["series"])):
                    return record
    with open(scene_path, "w") as f:
        f.write(text)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    start = time.monotonic()
    proc = subprocess.run([program, "run", "-q", scene_path, *extra_args], env=env, capture_output=True, text=True)
    seconds = time.monotonic() - start
    with open(os.path.join(directory, "pfsph.log"), "w") as log:
        log.write(proc.stdout + proc.stderr)
    record = {
        "scene": scene_path,
        "series": os.path.join(directory, scene["name"] + "_series.csv"),
        "wall_seconds": seconds,
        "threads": threads,
        "program": program_stamp,
        "returncode": proc.returncode,
        "message": (proc.stderr.strip().splitlines() or [""])[-1],
    }
    with open(record_path, "w") as r:
        json.dump(record, r, indent=1)
    return record


def run_all(jobs, workers=2, threads=1):
    """Runs (scene, directory) pairs `workers` at a time, `threads` each (on this 2-core machine two
    single-thread runs get more done than one two-thread run). Returns the records in input order."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(run_scene, scene, directory, threads) for scene, directory in jobs]
        records = []
        for (scene, directory), fut in zip(jobs, futures):
            record = fut.result()
            status = "ok" if record["returncode"] == 0 else f"FAILED ({record['message']})"
            print(f"  {directory}: {record['wall_seconds']:.0f} s, {status}", flush=True)
            records.append(record)
        return records


def run_program(program, arguments, directory):
    """One run of a scan program that prints a CSV header and one row (static_droplet_scan,
    contact_angle_scan), on one thread: a record with the row as a dict and the wall time. A run already
    made with the same arguments by the same program is reused (like run_scene)."""
    os.makedirs(directory, exist_ok=True)
    record_path = os.path.join(directory, "run.json")
    stamp = program_hash(program)
    arguments = [str(a) for a in arguments]
    if os.path.exists(record_path):
        with open(record_path) as f:
            record = json.load(f)
        if record.get("arguments") == arguments and record.get("program") == stamp and record.get("returncode") == 0:
            return record
    start = time.monotonic()
    proc = subprocess.run([program, *arguments], env=dict(os.environ, OMP_NUM_THREADS="1"), capture_output=True, text=True)
    rows = list(csv.DictReader(proc.stdout.splitlines()))
    record = {"arguments": arguments, "program": stamp, "returncode": proc.returncode, "wall_seconds": time.monotonic() - start,
              "row": rows[0] if rows else {}, "message": (proc.stderr.strip().splitlines() or [""])[-1]}
    with open(record_path, "w") as f:
        json.dump(record, f, indent=1)
    return record


def run_programs(program, jobs, workers):
    """(arguments, directory) pairs through run_program, `workers` at a time; records in input order."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(run_program, program, arguments, directory) for arguments, directory in jobs]
        records = []
        for (arguments, directory), fut in zip(jobs, futures):
            record = fut.result()
            print(f"  {directory}: {record['wall_seconds']:.0f} s, {record['row'].get('outcome', 'FAILED: ' + record['message'])}",
                  flush=True)
            records.append(record)
        return records


def read_series(path):
    """The run's NAME_series.csv as columns of floats (the '#' provenance lines skipped)."""
    return series_csv.read_series(path)[1]


def impact_speed(weber, diameter, liquid=WATER):
    """U of a drop of `diameter` at Weber number We = rho U^2 D / sigma."""
    return math.sqrt(weber * liquid["surface_tension"] / (liquid["density"] * diameter))


def interpolate(curve, t):
    """The value at t on a curve of (t, value) points sorted by t; nan outside it."""
    for (t0, r0), (t1, r1) in zip(curve, curve[1:]):
        if t0 <= t <= t1:
            return r0 + (r1 - r0) * (t - t0) / (t1 - t0) if t1 > t0 else r0
    return math.nan


def rms_relative(pairs):
    """sqrt(mean(((value - reference) / reference)^2)) over the (value, reference) pairs whose reference
    is finite and positive; nan if there is none."""
    squares = [((v - ref) / ref) ** 2 for v, ref in pairs if math.isfinite(ref) and ref > 0]
    return math.sqrt(sum(squares) / len(squares)) if squares else math.nan


def write_rows(path, rows):
    """A list of dicts as CSV (columns in the first row's order)."""
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    print(f"wrote {path}")


def power_law_fit(t, r, lo, hi):
    """Least-squares line through (log t, log r) for lo <= t <= hi: returns (alpha, C, points) of
    r = C t^alpha, or (nan, nan, n) with fewer than three points."""
    pts = [(math.log(a), math.log(b)) for a, b in zip(t, r) if lo <= a <= hi and a > 0 and b > 0]
    n = len(pts)
    if n < 3:
        return math.nan, math.nan, n
    mx = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    sxy = sum((p[0] - mx) * (p[1] - my) for p in pts)
    alpha = sxy / sxx
    return alpha, math.exp(my - alpha * mx), n


def speed_accuracy_chart(points, path_png, title, error_label, criterion=None,
                         time_label="wall time of the run(s) [s] (one core each)"):
    """The chart the validation asks for: error (log) against wall time (log), each point labelled. `points`:
    dicts with label, wall_seconds, error and an optional series (points of one series are joined).
    `criterion`: an error level drawn as a dashed line (the case's tolerance)."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for series in sorted({p.get("series", "") for p in points}):
        pts = sorted((p for p in points if p.get("series", "") == series and p["error"] > 0), key=lambda p: p["wall_seconds"])
        if not pts:
            continue
        ax.loglog([p["wall_seconds"] for p in pts], [p["error"] for p in pts], "o-", label=series or None)
        for p in pts:
            ax.annotate(p["label"], (p["wall_seconds"], p["error"]), textcoords="offset points", xytext=(4, 4), fontsize=7)
    if criterion is not None:
        ax.axhline(criterion, color="k", ls="--", lw=0.8, label=f"criterion ({criterion:g})")
    ax.set(xlabel=time_label, ylabel=error_label, title=title)
    if any(p.get("series") for p in points) or criterion is not None:
        ax.legend(fontsize=7, framealpha=0.5)
    csv_figure.save(fig, path_png)
