#!/usr/bin/python3
"""Checks a long run's time series (NAME_series.csv) for the soak criteria and prints them:
no particle lost (fluid + removed constant, wall count constant), no growth in time per step (median
of the last third within 1.5 x the median of the middle third: the first rows include start-up) and no
growth in resident memory beyond what the neighbour lists explain: the last row may exceed the median of
the first third after start-up by twice the lists' growth (a list that outgrows its block is moved, and
its old block may stay on the heap) plus 5 % + 1 MB.

Usage: scripts/check_soak.py SERIES.csv
"""
import statistics
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from series_csv import read_series  # noqa: E402


def main():
    _, c = read_series(sys.argv[1])
    rows = len(c["time_s"])
    if rows < 9:
        raise SystemExit(f"{sys.argv[1]}: {rows} rows, too few for a soak check (need 9)")
    accounted = [int(f + r) for f, r in zip(c["fluid_particles"], c["removed_particles"])]
    walls = {int(w) for w in c["wall_particles"]}
    third = rows // 3
    middle = statistics.median(c["wall_seconds_per_step"][third:2 * third])
    last = statistics.median(c["wall_seconds_per_step"][2 * third:])
    memory_start = statistics.median(c["resident_memory_MB"][1:third + 1])
    memory_end = c["resident_memory_MB"][-1]
    lists = c["neighbour_lists_MB"]
    lists_start = statistics.median(lists[1:third + 1])
    list_growth = max(0.0, max(lists[1:]) - lists_start)
    memory_allowed = memory_start + 2 * list_growth + 0.05 * memory_start + 1
    print(f"rows {rows}, simulated {c['time_s'][-1]:.4g} s, steps {int(c['steps'][-1])}")
    print(f"particles: fluid + removed from {accounted[0]} to {accounted[-1]} (min {min(accounted)}, max {max(accounted)}), "
          f"removed {int(c['removed_particles'][-1])}, wall counts {sorted(walls)}")
    print(f"seconds per step: middle third {middle:.4g}, last third {last:.4g} (ratio {last / middle:.3f})")
    print(f"resident memory: {memory_start:.1f} MB early, {memory_end:.1f} MB at the end (allowed {memory_allowed:.1f}); "
          f"neighbour lists {lists_start:.2f} MB early, {lists[-1]:.2f} MB at the end, largest {max(lists[1:]):.2f}")
    ok = len(set(accounted)) == 1 and len(walls) == 1 and last <= 1.5 * middle and memory_end <= memory_allowed
    print("soak: " + ("passed" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
