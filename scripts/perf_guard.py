#!/usr/bin/python3
"""Performance guard: `pfsph bench` on the small scenes against the baselines committed in
docs/performance/guard_baseline.csv, failing on a regression beyond the noise.

Speed is compared as a ratio to the machine's yardstick (build/.../tests/bench/pfsph_pair_yardstick,
a pair loop sharing no code with pfsph), run just before and after each bench run, so that a slower or
busier machine moves both. Each scene runs ROUNDS times at one thread; the median ratio must not fall
below the baseline by more than max(15 %, 3 x the baseline's spread), and the median peak resident
memory per particle must not exceed the baseline by more than 10 % + 8 B (the same binary's peak
has read 7 % apart at different times on this machine). Speed is judged only on the
processor the baseline was measured on (its name is in the file); memory everywhere. The memory goals
of the baseline file are printed beside (met or not); they do not fail the guard.

Usage: scripts/perf_guard.py [--build build/release] [--rounds 3] [--update]
  --update   measure and write the baseline file instead of checking against it
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BASELINE = os.path.join(ROOT, "docs", "performance", "guard_baseline.csv")
# The scenes the guard runs (small: the whole guard takes about a minute) and their memory goals.
SCENES = {"dambreak_summation_dx0.02": 400, "droplet_free_R10": 1200, "droplet_air_R10": 1200}
FIELDS = ["scene", "ratio", "ratio_spread", "peak_bytes_per_particle", "memory_goal_bytes_per_particle", "cpu"]


def cpu_model():
    """The processor's name: a speed baseline holds for the processor it was measured on."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def run(command):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    out = subprocess.run(command, capture_output=True, text=True, env=env)
    if out.returncode != 0:
        sys.exit(f"perf_guard: {' '.join(command)} failed:\n{out.stdout}{out.stderr}")
    return out.stdout


def value(text, key):
    match = re.search(rf"\b{key}=([0-9.eE+-]+)", text)
    if not match:
        sys.exit(f"perf_guard: no {key} in:\n{text}")
    return float(match.group(1))


def measure(build, scene, rounds):
    pfsph = os.path.join(build, "apps", "pfsph")
    yardstick = os.path.join(build, "tests", "bench", "pfsph_pair_yardstick")
    ratios, memory = [], []
    for _ in range(rounds):
        before = value(run([yardstick]), "pairs_per_s")
        bench = run([pfsph, "bench", "--scene", scene, "--threads", "1", "--no-passes"])
        after = value(run([yardstick]), "pairs_per_s")
        ratios.append(value(bench, "particle_steps_per_s") / (0.5 * (before + after)))
        memory.append(value(bench, "peak_rss_bytes_per_particle"))
    return ratios, memory


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "release"))
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--update", action="store_true")
    args = parser.parse_args()

    measured = {}
    for scene in SCENES:
        ratios, memory = measure(args.build, scene, args.rounds)
        measured[scene] = (statistics.median(ratios), (max(ratios) - min(ratios)) / statistics.median(ratios), statistics.median(memory))

    if args.update:
        with open(BASELINE, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(FIELDS)
            for scene, (ratio, spread, peak) in measured.items():
                writer.writerow([scene, f"{ratio:.4g}", f"{spread:.3f}", f"{peak:.0f}", SCENES[scene], cpu_model()])
        print(f"perf_guard: wrote {os.path.relpath(BASELINE, ROOT)}")
        return 0

    with open(BASELINE, newline="") as f:
        baseline = {row["scene"]: row for row in csv.DictReader(f)}
    failures = 0
    print(f"{'scene':28} {'ratio':>9} {'baseline':>9} {'allowed':>9} {'B/particle':>10} {'baseline':>9} {'goal':>6}")
    for scene, (ratio, spread, peak) in measured.items():
        base = baseline[scene]
        base_ratio, base_peak = float(base["ratio"]), float(base["peak_bytes_per_particle"])
        allowed_ratio = base_ratio * (1 - max(0.15, 3 * float(base["ratio_spread"])))
        allowed_peak = base_peak * 1.10 + 8
        goal = float(base["memory_goal_bytes_per_particle"])
        verdict = []
        same_cpu = base["cpu"] == cpu_model()
        if not same_cpu:
            verdict.append("(speed not judged: baseline from another processor)")
        if same_cpu and ratio < allowed_ratio:
            verdict.append("SLOWER")
        if peak > allowed_peak:
            verdict.append("MORE MEMORY")
        failures += "SLOWER" in verdict or "MORE MEMORY" in verdict
        print(f"{scene:28} {ratio:9.4g} {base_ratio:9.4g} {allowed_ratio:9.4g} {peak:10.0f} {base_peak:9.0f} {goal:6.0f}"
              f"  {'memory goal met' if peak <= goal else 'memory goal missed'}  {' '.join(verdict) or 'ok'}")
    print("perf_guard: " + ("ok" if failures == 0 else f"{failures} scene(s) regressed beyond the noise"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
