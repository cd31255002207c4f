#!/usr/bin/env python3
"""A run stopped by SIGINT at a random step and restarted ends bit for bit as the run that went
through: every snapshot the restarted run wrote (the final state among them) equal to the
uninterrupted run's of the same step, on the same time grid, and a final checkpoint at the same step
equal dataset for dataset (provenance aside).
The stops fall where they fall (a signal comes at any step); the seed is printed to replay them.

usage: restart_after_interrupt.py PFSPH SCENE COMPARE WORKDIR END_TIME SNAPSHOT_INTERVAL [STOPS]"""
import os
import pathlib
import random
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

pfsph, scene, compare, work, end, interval = sys.argv[1:7]
stops = int(sys.argv[7]) if len(sys.argv) > 7 else 3
work = pathlib.Path(work)
shutil.rmtree(work, ignore_errors=True)
work.mkdir(parents=True)
env = dict(os.environ, OMP_NUM_THREADS="1")
common = [pfsph, "run", scene, "--end-time", end, "--snapshot-interval", interval, "--checkpoint-minutes", "1000", "-q"]
seed = int(os.environ.get("PFSPH_TEST_SEED", time.time_ns() % 1_000_000))
rng = random.Random(seed)
print(f"seed {seed} (PFSPH_TEST_SEED={seed} replays these stops)")


def snapshots(index):
    with h5py.File(index, "r") as f:
        return {step: {k: f[step]["fluid"][k][()] for k in ("position", "velocity", "density")} for step in f}


start = time.monotonic()
straight = work / "straight"
done = subprocess.run(common + ["-o", str(straight), "--checkpoint", str(work / "straight.h5")], env=env, capture_output=True, text=True)
if done.returncode != 0:
    sys.exit(f"the uninterrupted run failed:\n{done.stderr}")
duration = time.monotonic() - start
reference = snapshots(next(straight.glob("*.h5")))
faults = []
for k in range(stops):
    out, checkpoint = work / f"stopped_{k}", work / f"stopped_{k}.h5"
    running = subprocess.Popen(common + ["-o", str(out), "--checkpoint", str(checkpoint)], env=env,
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(rng.uniform(0.15, 0.85) * duration)
    running.send_signal(signal.SIGINT)
    _, err = running.communicate()
    if running.returncode != 130:
        print(f"stop {k}: the run was not interrupted (exit {running.returncode}); the machine was faster than measured")
        continue
    with h5py.File(checkpoint, "r") as f:
        step = int(f.attrs["steps"])
    restarted = subprocess.run(common + ["-o", str(out), "--restart", str(checkpoint), "--checkpoint", str(work / f"restarted_{k}.h5")],
                               env=env, capture_output=True, text=True)
    if restarted.returncode != 0:
        faults.append(f"stopped at step {step}: the restart failed:\n{restarted.stderr}")
        continue
    # Checkpoints come every tenth of the run from its start: the restarted run's last one is at the
    # end only when its clock fell so; then the whole restart state (accelerations, counters) compares.
    final = work / f"restarted_{k}.h5"
    with h5py.File(work / "straight.h5", "r") as a:
        compared = final.exists() and h5py.File(final, "r").attrs["steps"] == a.attrs["steps"]
    if compared:
        same = subprocess.run([sys.executable, compare, str(work / "straight.h5"), str(final), "--skip-attribute", "provenance"],
                              capture_output=True, text=True)
        if same.returncode != 0:
            faults.append(f"stopped at step {step}: the final checkpoint differs: {same.stdout.strip()}")
    index = next(out.glob(f"*_from_step_{step}.h5"))
    later = snapshots(index)
    if not later:
        faults.append(f"stopped at step {step}: the restarted run wrote no snapshot")
    for name, fields in later.items():
        if name not in reference:
            faults.append(f"stopped at step {step}: snapshot {name} is off the uninterrupted run's grid")
        elif not all(np.array_equal(fields[f], reference[name][f]) for f in fields):
            faults.append(f"stopped at step {step}: snapshot {name} differs")
    print(f"stop {k}: at step {step}, restarted: {len(later)} snapshots compared" + (", final checkpoint compared" if compared else ""))
if faults:
    sys.exit("\n".join(faults))
