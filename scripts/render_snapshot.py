#!/usr/bin/python3
"""Pictures of a run's particles from its HDF5 snapshots (NAME.h5, written by `pfsph run`).

Usage: scripts/render_snapshot.py RUN.h5 OUT_PREFIX [every [field]]
Writes OUT_PREFIX_NNNN.png for every `every`-th snapshot (0 or absent: 4 pictures spread over the run)
and OUT_PREFIX_sequence.png, a strip of those frames. Each frame has a side view (x–z) and a top
view (x–y): the liquid coloured by `field` (speed, the default; pressure; density), wall particles
grey and drawn first. Only fluid particles within
the middle third of the hidden axis are drawn in the side view, a slice, so that the inside of a
splash is visible; the top view shows all of them.
"""
import os
import sys

import one_line_errors

one_line_errors.install("render")

import h5py  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def snapshot_groups(h5):
    """Step groups in time order. Each is an external link to a file in NAME_snapshots/ beside the
    index: a missing one is named, not left to HDF5's message."""
    names = [name for name in h5 if name.startswith("step_")]
    for name in names:
        link = h5.get(name, getlink=True)
        if isinstance(link, h5py.ExternalLink):
            target = os.path.join(os.path.dirname(os.path.abspath(h5.filename)), link.filename)
            if not os.path.isfile(target):
                raise ValueError(f"{h5.filename}: snapshot {name} is missing: {link.filename} is not beside the index "
                                 "(copy the index with its _snapshots folder)")
        try:
            h5[name].attrs["time"]
        except (OSError, KeyError) as e:
            raise ValueError(f"{h5.filename}: snapshot {name} is not readable ({e})") from None
    return sorted(names, key=lambda n: h5[n].attrs["time"])


def walls_of(group):
    return [group[name]["position"][...] for name in group if name.startswith("wall_")]


def slab(points, axis, reference, fraction=1 / 3):
    """Mask of the points in the middle `fraction` of the reference points' extent along `axis`."""
    lo, hi = reference[:, axis].min(), reference[:, axis].max()
    middle, half = 0.5 * (lo + hi), 0.5 * fraction * (hi - lo) + 1e-12
    return np.abs(points[:, axis] - middle) <= half


def inside(points, limits):
    """Mask of the points inside the picture's limits [mm] on all three axes."""
    mask = np.ones(len(points), bool)
    for k, (lo, hi) in enumerate(limits):
        mask &= (points[:, k] * 1e3 >= lo) & (points[:, k] * 1e3 <= hi)
    return mask


FIELDS = {"speed": "|u| [m/s]", "pressure": "p [Pa]", "density": "rho [kg/m3]"}


def field_values(group, field):
    """The chosen field for the liquid particles of one snapshot."""
    if field == "speed":
        velocity = liquid(group, "velocity")
        return np.linalg.norm(velocity, axis=1) if len(velocity) else np.zeros(0)
    return liquid(group, field)


def draw_view(ax, fluid, speed, walls, horizontal, vertical, hidden, vmax, limits, cut, vmin=0.0):
    marker = float(np.clip(3e4 / max(1, len(fluid)), 2, 25))  # small drops get visible dots
    for w in walls:
        w = w[inside(w, limits)]
        if not len(w):
            continue
        keep = slab(w, hidden, fluid if len(fluid) else w) if cut else np.ones(len(w), bool)
        ax.scatter(w[keep, horizontal] * 1e3, w[keep, vertical] * 1e3, s=0.5 * marker, c="0.75", linewidths=0)
    keep = slab(fluid, hidden, fluid) if cut and len(fluid) else np.ones(len(fluid), bool)
    order = np.argsort(fluid[keep, hidden])  # far particles first
    sc = ax.scatter(fluid[keep][order, horizontal] * 1e3, fluid[keep][order, vertical] * 1e3, s=marker,
                    c=speed[keep][order], cmap="viridis", vmin=vmin, vmax=vmax, linewidths=0)
    names = "xyz"
    ax.set(xlabel=f"{names[horizontal]} [mm]", ylabel=f"{names[vertical]} [mm]", aspect="equal")
    ax.set_xlim(limits[horizontal])
    ax.set_ylim(limits[vertical])
    return sc


def liquid(group, field):
    """A fluid dataset restricted to the liquid (phase 0): a modelled gas fills the box and would hide it."""
    values = group["fluid"][field][...]
    if "phase" in group["fluid"] and len(values):
        values = values[group["fluid"]["phase"][...] == 0]
    return values


def extent(h5, groups):
    """Axis limits [mm] covering the fluid of every frame, with a margin; walls are drawn inside them."""
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for name in groups:
        x = liquid(h5[name], "position")
        if len(x):
            lo, hi = np.minimum(lo, x.min(axis=0)), np.maximum(hi, x.max(axis=0))
    margin = 0.35 * (hi - lo).max()  # enough to show the wall the fluid meets
    return [((lo[k] - margin) * 1e3, (hi[k] + margin) * 1e3) for k in range(3)]


def render(h5, name, limits, span, axes, field):
    group = h5[name]
    fluid = liquid(group, "position")
    values = field_values(group, field)
    walls = walls_of(group)
    side = draw_view(axes[0], fluid, values, walls, 0, 2, 1, span[1], limits, cut=True, vmin=span[0])
    draw_view(axes[1], fluid, values, walls, 0, 1, 2, span[1], limits, cut=False, vmin=span[0])
    t = group.attrs["time"]
    axes[0].set_title(f"t = {1e3 * t:.3f} ms, side (slice)", fontsize=9)
    axes[1].set_title(f"{len(fluid)} liquid particles, top", fontsize=9)
    return side


def main():
    if len(sys.argv) < 3:
        raise ValueError(f"usage: {sys.argv[0]} RUN.h5 OUT_PREFIX [every [field]]")
    field = sys.argv[4] if len(sys.argv) > 4 else "speed"
    if field not in FIELDS:
        raise ValueError(f"unknown field '{field}' (known: {', '.join(FIELDS)})")
    source, prefix = sys.argv[1], sys.argv[2]
    os.makedirs(os.path.dirname(prefix) or ".", exist_ok=True)
    try:
        h5 = h5py.File(source, "r")
    except OSError as e:
        raise ValueError(f"{source}: not a readable pfsph snapshot file ({e})") from None
    with h5:
        groups = snapshot_groups(h5)
        if not groups:
            raise ValueError(f"{source}: no snapshots")
        every = int(sys.argv[3]) if len(sys.argv) > 3 and int(sys.argv[3]) > 0 else max(1, (len(groups) - 1) // 3)
        chosen = groups[::every]
        if groups[-1] not in chosen:
            chosen.append(groups[-1])
        limits = extent(h5, chosen)
        values = [field_values(h5[n], field) for n in chosen]
        lo = 0.0 if field == "speed" else min(v.min(initial=np.inf) for v in values)
        hi = max(v.max(initial=-np.inf) for v in values)
        span = (lo if np.isfinite(lo) else 0.0, max(hi, lo + 1e-12) if np.isfinite(hi) else 1.0)
        strip, strip_axes = plt.subplots(2, len(chosen), figsize=(3.2 * len(chosen), 6.4), squeeze=False)
        for k, name in enumerate(chosen):
            fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
            sc = render(h5, name, limits, span, axes, field)
            fig.colorbar(sc, ax=axes, label=FIELDS[field], shrink=0.8)
            target = f"{prefix}_{k:04d}.png"
            fig.savefig(target, dpi=110)
            plt.close(fig)
            print(f"wrote {target}")
            render(h5, name, limits, span, strip_axes[:, k], field)
        strip.tight_layout()
        strip.savefig(f"{prefix}_sequence.png", dpi=100)
        print(f"wrote {prefix}_sequence.png")


if __name__ == "__main__":
    main()
