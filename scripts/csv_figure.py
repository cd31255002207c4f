"""Shared plumbing of the validation plot scripts: read a CSV written by a test, save a PNG (Agg)."""
import csv

import matplotlib

matplotlib.use("Agg")


def paths(argv, default_csv=None):
    """(CSV, PNG) from the command line; the PNG defaults to the CSV's name with .png."""
    source = argv[1] if len(argv) > 1 else default_csv
    if source is None:
        raise SystemExit(f"usage: {argv[0]} CSV [PNG]")
    return source, argv[2] if len(argv) > 2 else source.rsplit(".", 1)[0] + ".png"


def read_columns(source):
    """Every column of the CSV as a list of floats, by header name."""
    with open(source, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(row[key]) for row in rows] for key in rows[0]}


def save(fig, target_png):
    fig.tight_layout()
    fig.savefig(target_png, dpi=120)
    print(f"wrote {target_png}")
