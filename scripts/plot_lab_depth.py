#!/usr/bin/env python3
"""A depth map CSV (damsph depth / damsph lab depth: x [m],y [m],depth [m],...)
as a PNG: depth in mm, cells without a value (-9999) left blank.

    python3 scripts/plot_lab_depth.py OUT/instants/depth_0010.csv depth.png
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def main(csv_path, png_path):
    data = np.genfromtxt(csv_path, delimiter=",", names=True)
    x, y, h = data["x_m"], data["y_m"], data["depth_m"]
    xs, ys = np.unique(x), np.unique(y)
    grid = np.full((ys.size, xs.size), np.nan)
    grid[np.searchsorted(ys, y), np.searchsorted(xs, x)] = np.where(h == -9999, np.nan, h * 1000)
    cell = xs[1] - xs[0] if xs.size > 1 else 1
    fig, ax = plt.subplots(figsize=(6, 4.5))
    im = ax.imshow(grid, origin="lower", cmap="viridis",
                   extent=(xs[0] - cell / 2, xs[-1] + cell / 2, ys[0] - cell / 2, ys[-1] + cell / 2))
    fig.colorbar(im, ax=ax, label="depth [mm]")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(csv_path.split("/")[-1])
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
