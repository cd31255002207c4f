#!/usr/bin/python3
"""Exit 0 if a PNG exists and is not a blank frame: some pixels differ from the background.

Usage: scripts/check_png.py IMAGE.png [min_fraction]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

image = mpimg.imread(sys.argv[1])
need = float(sys.argv[2]) if len(sys.argv) > 2 else 0.01
rgb = image[..., :3]
background = rgb[0, 0]
differs = (abs(rgb - background).sum(axis=-1) > 0.05).mean()
print(f"{sys.argv[1]}: {image.shape[1]} x {image.shape[0]} pixels, {100 * differs:.1f} % differ from the background")
sys.exit(0 if differs >= need else 1)
