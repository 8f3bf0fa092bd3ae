#!/usr/bin/python3
"""PNG maps of `damsph hazard`: reads OUT/hazard_envelope.csv and draws, in
the model's coordinates, the prototype envelopes (depth, speed, u*y, arrival
time, Defra HR) with colour bars and the hazard classes with legends,
cropped to the cells ever wet.

Usage: /usr/bin/python3 scripts/plot_hazard.py OUT_DIR
(damsph hazard runs it itself unless --no-plots; needs numpy and matplotlib,
Debian python3-numpy and python3-matplotlib.)
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

NODATA = -9999.0

CONTINUOUS = [
    ("max_depth_prototype", "maximum depth, prototype", "m", "Blues"),
    ("max_speed_prototype", "maximum speed, prototype", "m/s", "viridis"),
    ("max_unit_discharge_prototype", "maximum u*y, prototype", "m2/s", "magma_r"),
    ("arrival_time_prototype", "arrival time, prototype", "s", "plasma"),
    ("defra_hazard_rating", "Defra hazard rating HR", "-", "inferno_r"),
]
CLASSES = [
    ("resba_loss", "RESBA vulnerability", [(0, "V0"), (30, "V30"), (70, "V70"), (100, "V100")]),
    ("clausen_clark_class", "Clausen & Clark (1990)",
     [(1, "inundation"), (2, "partial damage"), (3, "total destruction")]),
    ("arr2019_class", "ARR 2019 hazard", [(k, "H%d" % k) for k in range(1, 7)]),
    ("defra_class", "Defra hazard (FD2321)",
     [(1, "low"), (2, "danger for some"), (3, "danger for most"), (4, "danger for all")]),
    ("swiss_intensity", "Swiss intensity", [(1, "low"), (2, "moderate"), (3, "high")]),
]
PALETTE = ["#2c7bb6", "#abd9e9", "#ffffbf", "#fdae61", "#d7191c", "#7b0000"]


def read(path):
    with open(path) as f:
        names = [h.split(" [")[0] for h in f.readline().strip().split(",")]
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}


def grid(cols, name):
    xs, ys = np.unique(cols["x"]), np.unique(cols["y"])
    z = np.full((len(ys), len(xs)), np.nan)
    ix, iy = np.searchsorted(xs, cols["x"]), np.searchsorted(ys, cols["y"])
    v = cols[name].astype(float)
    z[iy, ix] = np.where(v == NODATA, np.nan, v)
    dx = xs[1] - xs[0] if len(xs) > 1 else 1.0
    dy = ys[1] - ys[0] if len(ys) > 1 else 1.0
    extent = [xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2]
    return z, extent


def wet_crop(cols):
    """The extent of the cells ever wet, padded by 8 % and two cells; None if none."""
    wet = cols["arrival_time_model"] != NODATA
    if not np.any(wet):
        return None
    xs = np.unique(cols["x"])
    cell = xs[1] - xs[0] if len(xs) > 1 else 1.0
    x, y = cols["x"][wet], cols["y"][wet]
    x0, x1, y0, y1 = x.min() - cell / 2, x.max() + cell / 2, y.min() - cell / 2, y.max() + cell / 2
    pad = 0.08 * max(x1 - x0, y1 - y0) + 2 * cell
    return [x0 - pad, x1 + pad, y0 - pad, y1 + pad]


def axes(title, crop):
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.set_title(title)
    ax.set_xlabel("x model (m)")
    ax.set_ylabel("y model (m)")
    ax.set_aspect("equal")
    if crop:
        ax.set_xlim(crop[0], crop[1])
        ax.set_ylim(crop[2], crop[3])
    return fig, ax


def main(out):
    cols = read(os.path.join(out, "hazard_envelope.csv"))
    crop = wet_crop(cols)  # the maps show where the water went
    written = []
    for name, title, unit, cmap in CONTINUOUS:
        z, extent = grid(cols, name)
        fig, ax = axes(title, crop)
        im = ax.imshow(z, origin="lower", extent=extent, cmap=cmap, interpolation="nearest")
        fig.colorbar(im, ax=ax, label="%s (%s)" % (title.split(",")[0], unit))
        written.append(save(fig, out, name))
    for name, title, classes in CLASSES:
        z, extent = grid(cols, name)
        codes = [c for c, _ in classes]
        colours = PALETTE[: len(codes)] if len(codes) > 4 else [PALETTE[i] for i in (0, 2, 3, 4)][: len(codes)]
        bounds = [codes[0] - 0.5] + [(a + b) / 2 for a, b in zip(codes, codes[1:])] + [codes[-1] + 0.5]
        fig, ax = axes(title, crop)
        ax.imshow(z, origin="lower", extent=extent, cmap=ListedColormap(colours),
                  norm=BoundaryNorm(bounds, len(colours)), interpolation="nearest")
        ax.legend(handles=[Patch(color=c, label=l) for c, (_, l) in zip(colours, classes)],
                  loc="upper left", bbox_to_anchor=(1.02, 1), title="class (white: never wet)")
        written.append(save(fig, out, name))
    print("plot_hazard.py: " + " ".join(written))


def save(fig, out, name):
    path = os.path.join(out, "hazard_%s.png" % name)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
