#!/usr/bin/python3
"""docs/performance.md from docs/performance.in.md and the CSVs under docs/performance/data/.

  scripts/performance_report.py [--output PATH]      render the report from the committed data
  scripts/performance_report.py --measure [--rounds 3]
      first run `pfsph bench` on every scene at 1 and 2 threads, ROUNDS times alternating, and the
      pair-loop yardstick beside each round, and write the medians to docs/performance/data/
      (bench.csv, passes.csv, yardstick.csv); about 4 minutes per round here.
peers.csv holds the peer programs' own runs (PySPH, LAMMPS; scripts/bench_vs_peers.sh with the peer kit),
which do not change with pfsph; it is edited by hand from that script's table.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
from collections import defaultdict

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_template import markdown_table, read_csv, render, write_csv  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "docs", "performance", "data")
BENCH_COLUMNS = ["scene", "threads", "fluid", "wall", "steps", "dt", "passes_per_step", "particle_steps_per_s",
                 "spread", "sim_s_per_wall_s", "peak_rss_bytes_per_particle"]
PASS_COLUMNS = ["scene", "threads", "pass", "calls_per_step", "share", "support_pairs_per_s"]
# The memory goals per particle: the dam break's, and the droplets'.
MEMORY_GOAL = {"dambreak": 400, "droplet": 1200}


def fields(line):
    return dict(re.findall(r"([\w/.-]+)=([^\s]+)", line))


def run(command, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    out = subprocess.run(command, capture_output=True, text=True, env=env, check=True)
    return out.stdout


def measure(build, rounds):
    pfsph = os.path.join(build, "apps", "pfsph")
    yardstick = os.path.join(build, "tests", "bench", "pfsph_pair_yardstick")
    scenes = run([pfsph, "bench", "--help"], 1)
    names = re.search(r"default: all\):\s*([^\n]+)", scenes).group(1).split()
    bench, passes, yard = defaultdict(list), defaultdict(list), []
    for _ in range(rounds):
        yard.append(float(fields(run([yardstick], 1))["pairs_per_s"]))
        for name in names:
            for threads in (1, 2):
                for line in run([pfsph, "bench", "--scene", name, "--threads", str(threads)], threads).splitlines():
                    f = fields(line)
                    if line.startswith("bench "):
                        bench[(name, threads)].append(f)
                    elif line.startswith("pass "):
                        passes[(name, threads, f["pass"])].append(f)
    median = lambda runs, key: statistics.median(float(r[key]) for r in runs)  # noqa: E731
    bench_rows = []
    for (name, threads), runs in bench.items():
        speeds = [float(r["particle_steps_per_s"]) for r in runs]
        first = runs[0]
        bench_rows.append({"scene": name, "threads": threads, "fluid": first["fluid"], "wall": first["wall"], "steps": first["steps"],
                           "dt": f"{median(runs, 'dt'):.3g}", "passes_per_step": first["passes_per_step"],
                           "particle_steps_per_s": f"{statistics.median(speeds):.3g}",
                           "spread": f"{(max(speeds) - min(speeds)) / statistics.median(speeds):.3f}",
                           "sim_s_per_wall_s": f"{median(runs, 'sim_s_per_wall_s'):.3g}",
                           "peak_rss_bytes_per_particle": f"{median(runs, 'peak_rss_bytes_per_particle'):.0f}"})
    pass_rows = [{"scene": n, "threads": t, "pass": p, "calls_per_step": f"{median(r, 'calls_per_step'):.2f}",
                  "share": f"{median(r, 'share'):.2f}", "support_pairs_per_s": f"{median(r, 'support_pairs_per_s'):.3g}"}
                 for (n, t, p), r in passes.items()]
    write_csv(os.path.join(DATA, "bench.csv"), bench_rows, BENCH_COLUMNS)
    write_csv(os.path.join(DATA, "passes.csv"), pass_rows, PASS_COLUMNS)
    write_csv(os.path.join(DATA, "yardstick.csv"), [{"threads": 1, "pairs_per_s": f"{statistics.median(yard):.3g}",
                                                     "rounds": rounds}], ["threads", "pairs_per_s", "rounds"])


def scenes_table(bench):
    return markdown_table(bench, [("scene", "scene"), ("threads", "threads"), ("fluid", "fluid"), ("wall", "wall"),
                                  ("steps", "steps"), ("Δt [s]", "dt"), ("passes per step", "passes_per_step"),
                                  ("particle-steps/s", "particle_steps_per_s"), ("spread", "spread"),
                                  ("simulated s per wall s", "sim_s_per_wall_s"),
                                  ("peak RSS B/particle", "peak_rss_bytes_per_particle")])


def passes_table(passes):
    rows = [r for r in passes if r["threads"] == "1" and float(r["share"]) >= 0.01]
    return markdown_table(rows, [("scene", "scene"), ("pass", "pass"), ("calls per step", "calls_per_step"),
                                 ("share of the run", "share"), ("support pairs/s", "support_pairs_per_s")])


def peers_table(peers):
    return markdown_table(peers, [("code", "code"), ("dx", "dx"), ("threads", "threads"), ("N total", "particles"),
                                  ("Δt [s]", "dt"), ("evaluations per step", "evaluations_per_step"),
                                  ("particle-steps/s", "particle_steps_per_s"), ("simulated s per wall s", "sim_s_per_wall_s")])


def targets_table(bench, peers):
    by = {(r["scene"], r["threads"]): r for r in bench}
    rows = []
    for threads in ("1", "2"):
        ours = float(by[("dambreak_summation_dx0.02", threads)]["sim_s_per_wall_s"])
        for code, goal, low in (("PySPH", "≥ 3", 3.0), ("LAMMPS", "≥ 0.5 (stretch ≥ 1 at 2 threads)", 0.5)):
            peer = next(p for p in peers if p["code"].startswith(code) and p["threads"] == threads and p["dx"] == "0.02")
            ratio = ours / float(peer["sim_s_per_wall_s"])
            rows.append({"target": f"dam break dx 0.02, {threads} thread{'s' if threads != '1' else ''}: simulated s per wall s, pfsph summation / {code}",
                         "measured": f"{ratio:.2f}", "goal": goal, "met": "yes" if ratio >= low else "**no**"})
    for scene in sorted({r["scene"] for r in bench}):
        one, two = float(by[(scene, "1")]["particle_steps_per_s"]), float(by[(scene, "2")]["particle_steps_per_s"])
        rows.append({"target": f"{scene}: 2-thread speed-up", "measured": f"{two / one:.2f}", "goal": "(reported)", "met": "–"})
    for scene in ("dambreak_summation_dx0.02", "dambreak_continuity_dx0.02", "droplet_air_R10", "droplet_air_R15"):
        peak = float(by[(scene, "1")]["peak_rss_bytes_per_particle"])
        goal = MEMORY_GOAL[scene.split("_")[0]]
        rows.append({"target": f"{scene}: peak RSS per particle [B], 1 thread", "measured": f"{peak:.0f}", "goal": f"≤ {goal}",
                     "met": "yes" if peak <= goal else "**no**"})
    return markdown_table(rows, [("target", "target"), ("measured", "measured"), ("goal", "goal"), ("met", "met")])


def yardstick_table(yardstick):
    return markdown_table(yardstick, [("threads", "threads"), ("pairs/s", "pairs_per_s"), ("rounds", "rounds")])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--measure", action="store_true")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "release"))
    parser.add_argument("--output", default=os.path.join(ROOT, "docs", "performance.md"))
    args = parser.parse_args()
    if args.measure:
        measure(args.build, args.rounds)
    bench, passes = read_csv(os.path.join(DATA, "bench.csv")), read_csv(os.path.join(DATA, "passes.csv"))
    peers, yardstick = read_csv(os.path.join(DATA, "peers.csv")), read_csv(os.path.join(DATA, "yardstick.csv"))
    tables = {"scenes": scenes_table(bench), "passes": passes_table(passes), "peers": peers_table(peers),
              "targets": targets_table(bench, peers), "yardstick": yardstick_table(yardstick)}
    with open(os.path.join(ROOT, "docs", "performance.in.md")) as f:
        lines = render(f.readlines(), tables)
    with open(args.output, "w") as f:
        f.write("<!-- Generated by scripts/performance_report.py from docs/performance.in.md and docs/performance/data/: "
                "edit those. -->\n")
        f.writelines(lines)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
