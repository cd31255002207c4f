#!/usr/bin/env python3
"""A full disk at every write of a run, in turn. A short run (snapshots, time series, checkpoints)
is counted first; then it is repeated with the disk filling at write call N, for every N, through
the LD_PRELOAD shim tests/support/failing_writes.c. Each repetition must stop with exit code 1 and a
one-line error naming ENOSPC (no crash), leave no temporary file, and keep every snapshot it
completed (equal to the uninterrupted run's), indexes that list only complete snapshots, and
checkpoints whose frame and checksum hold.

usage: full_disk_every_write.py PFSPH SHIM SCENE NAME WORKDIR"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "support"))
from checkpoint_bytes import frame_fault  # noqa: E402

pfsph, shim, scene, name, work = sys.argv[1:6]
work = pathlib.Path(work)
RUN = ["run", scene, "--end-time", "1e-4", "--snapshot-interval", "4e-5", "--checkpoint-interval", "3e-5", "--quiet"]
failures = []


def run(out, fail_at=None, count_file=None):
    env = dict(os.environ, LD_PRELOAD=shim, OMP_NUM_THREADS="1")
    # Under AddressSanitizer the shim comes before its runtime in the library order, which it allows
    # when told: the shim only forwards to the next write().
    env["ASAN_OPTIONS"] = ":".join(filter(None, [os.environ.get("ASAN_OPTIONS"), "verify_asan_link_order=0"]))
    if fail_at is not None:
        env["PFSPH_FAIL_WRITE"] = str(fail_at)
    if count_file is not None:
        env["PFSPH_WRITE_COUNT_FILE"] = str(count_file)
    shutil.rmtree(out, ignore_errors=True)
    return subprocess.run([pfsph] + RUN + ["-o", str(out)], env=env, capture_output=True, text=True, timeout=120)


def checkpoint_fault(path):
    """Why the checkpoint at `path` would be refused, else None."""
    why = frame_fault(path.read_bytes())
    if why:
        return why
    with h5py.File(path, "r") as f:
        f["fluid/position"][()]
    return None


def snapshots(index):
    with h5py.File(index, "r") as f:
        return {step: f[step]["fluid/position"][()] for step in f}


def check(n, out, reference):
    def fail(why):
        failures.append(f"write {n}: {why}")

    errors = [line for line in result.stderr.splitlines() if line.strip()]
    if result.returncode != 1:
        fail(f"exit code {result.returncode} (1 expected), stderr: {result.stderr.strip()}")
    if len(errors) != 1 or not re.match(r"pfsph: error: .*(No space left on device|disk full)", errors[0]):
        fail(f"not one error line naming the full disk: {result.stderr.strip()!r}")
    left = [p.name for p in out.rglob("*") if p.name.endswith((".writing", ".linking", ".tmp"))]
    if left:
        fail(f"temporary files left: {left}")
    index = out / f"{name}.h5"
    listed = {}
    if index.exists():
        try:
            listed = snapshots(index)
        except Exception as e:  # noqa: BLE001 - any reader failure is the finding
            fail(f"the snapshot index does not read: {e}")
    for step, position in listed.items():
        if step not in reference or not np.array_equal(position, reference[step]):
            fail(f"snapshot {step} differs from the uninterrupted run's")
    xdmf = out / f"{name}.xmf"
    if xdmf.exists():
        try:
            items = [e.text for e in ElementTree.parse(xdmf).iter("DataItem")]
        except ElementTree.ParseError as e:
            fail(f"the XDMF is not well-formed: {e}")
            items = []
        for item in items:
            file = item.split(":")[0]
            step = pathlib.Path(file).stem
            if not (out / file).exists() or step not in listed:
                fail(f"the XDMF names {file}, which the index does not hold")
                break
    for checkpoint in out.glob(f"{name}_checkpoint.h5*"):
        why = checkpoint_fault(checkpoint)
        if why:
            fail(f"{checkpoint.name}: {why}")


baseline = work / "baseline"
count_file = work / "write_count"
work.mkdir(parents=True, exist_ok=True)
result = run(baseline, count_file=count_file)
if result.returncode != 0:
    sys.exit(f"the run without faults failed:\n{result.stderr}")
writes = int(count_file.read_text())
reference = snapshots(baseline / f"{name}.h5")
checkpoints = list(baseline.glob(f"{name}_checkpoint.h5*"))
if writes < 10 or len(reference) < 3 or len(checkpoints) < 2:
    sys.exit(f"the run makes {writes} writes, {len(reference)} snapshots, {len(checkpoints)} checkpoint files: too few to test")
for n in range(1, writes + 1):
    out = work / "failing"
    result = run(out, fail_at=n)
    check(n, out, reference)
if failures:
    print("\n".join(failures))
    sys.exit(f"{len(failures)} faults over {writes} failing writes")
print(f"full disk at each of {writes} writes: every run stopped cleanly and kept its completed output")
