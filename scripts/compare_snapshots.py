#!/usr/bin/python3
"""Exit 0 if two runs' HDF5 snapshot files hold bit-identical data: the same step groups with the same
attributes, and every dataset equal byte for byte. HDF5's own object timestamps are not compared.

Usage: scripts/compare_snapshots.py A.h5 B.h5 [--skip-attribute NAME ...]
(checkpoint files also compare: skip their `provenance`, which names the command line)
"""
import sys

import h5py
import numpy as np


def items(h5):
    """Every group and dataset by path. A snapshot index's top-level entries are external links to
    one file per snapshot, which visititems does not follow: each is opened and walked on its own."""
    found = {}
    for key in h5:
        top = h5[key]
        found[key] = top
        if isinstance(top, h5py.Group):
            top.visititems(lambda name, obj, key=key: found.__setitem__(f"{key}/{name}", obj))
    return found


def main():
    args = sys.argv[1:]
    skipped = set()
    while "--skip-attribute" in args:
        k = args.index("--skip-attribute")
        skipped.add(args[k + 1])
        del args[k:k + 2]
    a_path, b_path = args[0], args[1]
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        for key, value in a.attrs.items():  # the file's own (a checkpoint's time, steps)
            if key not in skipped and not np.array_equal(np.asarray(value), np.asarray(b.attrs.get(key))):
                print(f"file attribute {key} differs: {value} vs {b.attrs.get(key)}")
                return 1
        ia, ib = items(a), items(b)
        if set(ia) != set(ib):
            print(f"different contents: only in {a_path}: {sorted(set(ia) - set(ib))[:5]}, "
                  f"only in {b_path}: {sorted(set(ib) - set(ia))[:5]}")
            return 1
        datasets = 0
        for name, obj in sorted(ia.items()):
            other = ib[name]
            for key, value in obj.attrs.items():
                if key in skipped:
                    continue
                if not np.array_equal(np.asarray(value), np.asarray(other.attrs.get(key))):
                    print(f"{name}: attribute {key} differs: {value} vs {other.attrs.get(key)}")
                    return 1
            if isinstance(obj, h5py.Dataset):
                x, y = obj[...], other[...]
                if x.shape != y.shape or x.dtype != y.dtype or x.tobytes() != y.tobytes():
                    where = np.argwhere(x != y)[:3] if x.shape == y.shape else "shape"
                    print(f"{name}: data differ (first at {where})")
                    return 1
                datasets += 1
        print(f"{a_path} and {b_path}: {datasets} datasets bit-identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
