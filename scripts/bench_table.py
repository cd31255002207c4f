#!/usr/bin/env python3
"""Table of scripts/bench_vs_peers.sh: medians over rounds and the ratios of the targets.

Input: the raw log (lines `bench ...`, `pass ...` from pfsph bench; `pysph ...`, `lammps ...` from
run-peers.sh; `yardstick threads=T ...` from pair-yardstick, and `yardstick-beside scene=S threads=T ...`,
the yardstick run right after scene S at T threads). Ratios are taken within each round (the runs of one
round are next to each other in time) and their median is printed; the 2-thread speed-up of a scene is
compared with the speed-up of the yardstick runs beside it where the log has them.
Usage: bench_table.py RAW.txt
"""
import re
import statistics
import sys
from collections import defaultdict

C0 = 10.0 * (2.0 * 9.81 * 0.55) ** 0.5  # the peers' sound speed, 32.85 m/s


def fields(line):
    return dict(re.findall(r"([\w/.-]+)=([^\s]+)", line))


def med(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def fmt(v, spec=".3g"):
    return "–" if v is None else format(v, spec)


def main(path):
    rnd = 0
    bench = defaultdict(dict)   # (scene, threads) -> round -> fields
    passes = defaultdict(dict)  # (scene, threads, pass) -> round -> fields
    peers = defaultdict(dict)   # (code, dx, threads) -> round -> fields
    yard = defaultdict(dict)    # (kind, threads) -> round -> pairs/s
    beside = defaultdict(dict)  # (scene, threads) -> round -> CSR double pairs/s of the yardstick beside it
    header = []
    for line in open(path):
        line = line.rstrip("\n")
        if line.startswith("== round"):
            rnd = int(line.split()[2])
        elif line.startswith("# machine") or line.startswith("# load"):
            header.append(line[2:])
        elif line.startswith("bench "):
            f = fields(line)
            bench[(f["scene"], int(f["threads"]))][rnd] = f
        elif line.startswith("pass "):
            f = fields(line)
            passes[(f["scene"], int(f["threads"]), f["pass"])][rnd] = f
        elif line.startswith("pysph") or line.startswith("lammps"):
            f = fields(line)
            code = line.split()[0]
            t = int(f.get("threads", f.get("ranks")))
            peers[(code, f["dx"], t)][rnd] = f
        elif line.startswith("yardstick-beside"):
            f = fields(line)
            beside[(f["scene"], int(f["threads"]))][rnd] = float(f["pairs/s"])
        elif line.startswith("yardstick"):
            f = fields(line)
            t = int(f["threads"])
            kind = ("csr " if " csr " in line else "stencil ") + ("float" if " float " in line else "double")
            yard[(kind, t)][rnd] = float(f["pairs/s"])
    rounds = sorted({r for d in list(bench.values()) + list(peers.values()) for r in d})

    def val(d, key):
        return {r: float(f[key]) for r, f in d.items() if key in f}

    def ratio(a, b):
        """Median over rounds of a[r] / b[r]."""
        return med([a[r] / b[r] for r in a if r in b and b[r]])

    def speedup(d2, d1):
        return {r: d2[r] / d1[r] for r in d2 if r in d1 and d1[r]}

    out = []
    p = out.append
    p("## pfsph vs PySPH and LAMMPS, medians of %d alternating rounds" % len(rounds))
    p("")
    for h in header:
        p("- " + h)
    p("")
    dxs = sorted({k[1] for k in peers} | {re.sub(r".*_dx", "", k[0]) for k in bench if "_dx" in k[0]})
    p("### Dam break (SPHERIC tank, 3D): speed")
    p("")
    p("| code | dx | threads | N total | Δt [s] | evaluations (passes) per step | particle-steps/s | simulated s per wall s |")
    p("|---|---|---|---|---|---|---|---|")
    for dx in dxs:
        for t in (1, 2):
            for scheme in ("summation", "continuity"):
                d = bench.get(("dambreak_%s_dx%s" % (scheme, dx), t))
                if not d:
                    continue
                f0 = next(iter(d.values()))
                p("| pfsph %s | %s | %d | %s | %s | %s (%s) | %s | %s |" % (
                    scheme, dx, t, f0["total"], fmt(med(val(d, "dt").values()), ".3g"), f0["evals_per_step"],
                    f0["passes_per_step"], fmt(med(val(d, "particle_steps_per_s").values())),
                    fmt(med(val(d, "sim_s_per_wall_s").values()))))
            for code in ("pysph", "lammps"):
                d = peers.get((code, dx, t))
                if not d:
                    continue
                f0 = next(iter(d.values()))
                h = 1.3 * float(dx)
                dt = 0.25 * h / (1.1 * C0) if code == "pysph" else 0.1 * 2 * h / C0
                evals = "2 (2)" if code == "pysph" else "1 (1)"
                pss = val(d, "particle_steps_per_s")
                steps = float(f0["steps"])
                sim = {r: steps * dt / float(f["seconds"]) for r, f in d.items()}
                p("| %s | %s | %d | %s | %.3g | %s | %s | %s |" % (
                    "PySPH (obstacle, 1 wall layer)" if code == "pysph" else "LAMMPS",
                    dx, t, f0["N"], dt, evals, fmt(med(pss.values())), fmt(med(sim.values()))))
    p("")

    p("### Targets (ratios: median over rounds of the ratio within a round)")
    p("")
    p("| target | measured | goal | met |")
    p("|---|---|---|---|")

    def row(name, value, goal, ok):
        met = "–" if value is None or ok is None else ("yes" if ok(value) else "**no**")
        p("| %s | %s | %s | %s |" % (name, fmt(value), goal, met))

    for dx in dxs:
        for t in (1, 2):
            d = bench.get(("dambreak_summation_dx%s" % dx, t))
            if not d:
                continue
            sim = val(d, "sim_s_per_wall_s")
            for code, goal, g in (("pysph", "≥ 3", 3.0), ("lammps", "≥ 0.5 (2 thr.), stretch ≥ 0.5 (1) / ≥ 1 (2)", 0.5)):
                pd = peers.get((code, dx, t))
                if not pd:
                    continue
                h = 1.3 * float(dx)
                dt = 0.25 * h / (1.1 * C0) if code == "pysph" else 0.1 * 2 * h / C0
                psim = {r: float(f["steps"]) * dt / float(f["seconds"]) for r, f in pd.items()}
                row("dam break dx %s, %d thr.: simulated s per wall s, pfsph (summation) / %s" % (dx, t, code),
                    ratio(sim, psim), goal, lambda v, g=g: v >= g)
    # Pair throughput of the force pass per core vs LAMMPS's one pass per step (ordered pairs within the
    # support among all particles, wall-wall included, as LAMMPS pairs them).
    for dx in dxs:
        for t in (1, 2):
            key = ("dambreak_summation_dx%s" % dx, t)
            fp = passes.get(key + ("forces",))
            ld = peers.get(("lammps", dx, t))
            if not fp or not ld or key not in bench:
                continue
            allpairs = med(val(bench[key], "all_support_pairs_per_particle").values())
            pf = {r: float(f["support_pairs_per_s"]) / t for r, f in fp.items()}
            lam = {r: float(f["particle_steps_per_s"]) * allpairs / t for r, f in ld.items()}
            p_l = med(lam.values())
            row("dam break dx %s, %d thr.: force-pass pairs/s per core, pfsph / LAMMPS (LAMMPS %.3g = %.1f pairs per particle × particle-steps/s)"
                % (dx, t, p_l, allpairs), ratio(pf, lam), "≥ 1", lambda v: v >= 1)
    # Every pass against the yardstick's CSR gather (double) at the same thread count.
    for (scene, t, name), d in sorted(passes.items()):
        if not scene.startswith("dambreak_summation") and not scene.startswith("droplet"):
            continue
        y = yard.get(("csr double", t))
        if not y:
            continue
        # Pairs the pass evaluates: within the kernel support, or out to H_pf for the PF-SPH force pass
        # (older bench output has only the support count).
        pr = {r: float(f.get("reach_pairs_per_s", f["support_pairs_per_s"])) for r, f in d.items()}
        row("%s, %d thr.: pass %s, evaluated pairs/s / yardstick CSR double (%.3g)" % (scene, t, name, med(y.values())),
            ratio(pr, y), "≥ 0.5" if name == "forces" else "(reported)", (lambda v: v >= 0.5) if name == "forces" else None)
    ys = speedup(yard.get(("csr double", 2), {}), yard.get(("csr double", 1), {}))
    for scene in sorted({k[0] for k in bench}):
        d1, d2 = bench.get((scene, 1)), bench.get((scene, 2))
        if not d1 or not d2:
            continue
        s = speedup(val(d2, "particle_steps_per_s"), val(d1, "particle_steps_per_s"))
        yb = speedup(beside.get((scene, 2), {}), beside.get((scene, 1), {}))
        yref, where = (yb, "beside it") if yb else (ys, "of the round")
        per_round = [s[r] / yref[r] for r in s if r in yref and yref[r]]
        passing = sum(v >= 0.9 for v in per_round)
        row("%s: 2-thread speed-up %s / yardstick's %s (%s; %d of %d rounds ≥ 0.9)"
            % (scene, fmt(med(s.values())), fmt(med(yref.values())), where, passing, len(per_round)),
            ratio(s, yref), "≥ 0.9", lambda v: v >= 0.9)
    for (scene, t), d in sorted(bench.items()):
        if t != 1:
            continue
        goal = 400 if scene.startswith("dambreak") else 1500
        row("%s: peak RSS per particle [B] (growth over the start: %s)" % (scene, fmt(med(val(d, "rss_growth_bytes_per_particle").values()), ".0f")),
            med(val(d, "peak_rss_bytes_per_particle").values()), "≤ %d" % goal, lambda v, g=goal: v <= g)
    p("")
    p("### Yardstick (pair-yardstick.cpp, 125,000 particles, support 2.6 dx): pairs/s, medians")
    p("")
    p("| kind | 1 thread | 2 threads | speed-up |")
    p("|---|---|---|---|")
    for kind in ("stencil double", "stencil float", "csr double", "csr float"):
        a, b = yard.get((kind, 1), {}), yard.get((kind, 2), {})
        p("| %s | %s | %s | %s |" % (kind, fmt(med(a.values())), fmt(med(b.values())), fmt(med(speedup(b, a).values()))))
    p("")
    p("### pfsph passes (medians): seconds share of the run and pairs within the support per second")
    p("")
    p("| scene | threads | pass | calls per step | share | support pairs/s |")
    p("|---|---|---|---|---|---|")
    for (scene, t, name), d in sorted(passes.items()):
        p("| %s | %d | %s | %s | %s | %s |" % (scene, t, name, next(iter(d.values()))["calls_per_step"],
                                              fmt(med(val(d, "share").values()), ".2f"),
                                              fmt(med(val(d, "support_pairs_per_s").values()))))
    p("")
    p("### pfsph scenes (medians)")
    p("")
    p("| scene | threads | fluid | wall | steps | Δt [s] | passes per step | particle-steps/s | simulated s per wall s | peak RSS B/particle |")
    p("|---|---|---|---|---|---|---|---|---|---|")
    for (scene, t), d in sorted(bench.items()):
        f0 = next(iter(d.values()))
        p("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            scene, t, f0["fluid"], f0["wall"], f0["steps"], fmt(med(val(d, "dt").values())), f0["passes_per_step"],
            fmt(med(val(d, "particle_steps_per_s").values())), fmt(med(val(d, "sim_s_per_wall_s").values())),
            fmt(med(val(d, "peak_rss_bytes_per_particle").values()), ".0f")))
    print("\n".join(out))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
