#!/usr/bin/python3
"""Figures of `damsph lab compare`'s depth comparison (its OUT/depth folder):

  depth_difference.png   maps of experiment - model water depth at up to six
                         frames (diverging colours, white = equal; grey: no
                         experiment value, or dry in both)
  difference_summary.png mean and RMS of the difference per frame
  line_K.png             along each line: both depths at up to six frames,
                         and their difference

Usage: /usr/bin/python3 scripts/plot_lab_compare.py OUT/depth
(damsph lab compare runs it itself unless --no-plot; numpy and matplotlib,
Debian python3-numpy and python3-matplotlib.)
"""
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

NODATA = -9999.0


def read(path):
    """{column name without unit: float array} of a damsph CSV ('#' comments,
    empty cells as NaN)."""
    with open(path) as f:
        lines = [ln.rstrip("\n") for ln in f if ln.strip() and not ln.startswith("#")]
    names = [h.split(" [")[0] for h in lines[0].split(",")]
    rows = [[float(c) if c != "" else np.nan for c in ln.split(",")] for ln in lines[1:]]
    data = np.array(rows, dtype=float).reshape(len(rows), len(names))
    return {n: data[:, k] for k, n in enumerate(names)}


def grid(cols, name):
    xs, ys = np.unique(cols["x"]), np.unique(cols["y"])
    z = np.full((len(ys), len(xs)), np.nan)
    v = cols[name]
    z[np.searchsorted(ys, cols["y"]), np.searchsorted(xs, cols["x"])] = np.where(v == NODATA, np.nan, v)
    dx = xs[1] - xs[0] if len(xs) > 1 else 1.0
    dy = ys[1] - ys[0] if len(ys) > 1 else 1.0
    return z, [xs[0] - dx / 2, xs[-1] + dx / 2, ys[0] - dy / 2, ys[-1] + dy / 2]


def chosen(values, count=6):
    values = list(values)
    if len(values) <= count:
        return values
    return [values[int(round(k))] for k in np.linspace(0, len(values) - 1, count)]


def difference_maps(out, summary):
    frames = [int(n) for n, c in zip(summary["instant"], summary["compared cells"]) if c > 0]
    frames = chosen(frames)
    if not frames:
        return None
    maps = []
    for n in frames:
        cols = read(os.path.join(out, "difference_%04d.csv" % n))
        z, extent = grid(cols, "experiment_minus_model")
        maps.append((n, z * 1000, extent))
    finite = np.concatenate([np.abs(z[np.isfinite(z)]) for _, z, _ in maps])
    top = float(np.percentile(finite, 98)) if finite.size else 1.0
    top = top if top > 0 else 1.0
    columns = min(3, len(maps))
    rows = (len(maps) + columns - 1) // columns
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.6 * rows), squeeze=False)
    cmap = plt.get_cmap("RdBu").copy()
    cmap.set_bad("0.85")
    times = dict(zip(summary["instant"].astype(int), summary["experiment time"]))
    for ax, (n, z, extent) in zip(axes.flat, maps):
        im = ax.imshow(z, origin="lower", extent=extent, cmap=cmap, vmin=-top, vmax=top, interpolation="nearest")
        ax.set_title("frame %d, t = %.3f s" % (n, times.get(n, np.nan)), fontsize=9)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
    for ax in list(axes.flat)[len(maps):]:
        ax.set_visible(False)
    fig.colorbar(im, ax=axes, shrink=0.85, label="experiment - model depth (mm)")
    fig.suptitle("Water depth, experiment - model: blue where the experiment is deeper, red where the model is; "
                 "grey: not seen, or dry in both", fontsize=9)
    path = os.path.join(out, "depth_difference.png")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return path


def summary_plot(out, summary):
    fig, ax = plt.subplots(figsize=(7, 3.4))
    t = summary["experiment time"]
    ax.plot(t, summary["mean difference"] * 1000, "o-", ms=3, label="mean (bias)")
    ax.plot(t, summary["rms difference"] * 1000, "s-", ms=3, label="RMS")
    ax.axhline(0, color="0.5", lw=0.8)
    ax.set_xlabel("experiment time (s)")
    ax.set_ylabel("experiment - model (mm)")
    ax.set_title("Depth difference over the compared cells")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    path = os.path.join(out, "difference_summary.png")
    fig.savefig(path, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return path


def line_plot(path):
    cols = read(path)
    name = os.path.splitext(os.path.basename(path))[0]
    with open(path) as f:
        found = re.search(r"from \(.*?\) to \(.*?\) m", f.readline())
    title = name.replace("_", " ") + (" " + found.group(0) if found else "")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True)
    cmap = plt.get_cmap("viridis")
    frames = chosen(np.unique(cols["instant"]).astype(int))
    for k, n in enumerate(frames):
        sel = cols["instant"] == n
        colour = cmap(k / max(1, len(frames) - 1))
        t = cols["experiment time"][sel][0]
        top.plot(cols["s"][sel], cols["experiment depth"][sel] * 1000, "-", color=colour, lw=1.3,
                 label="frame %d (%.2f s)" % (n, t))
        top.plot(cols["s"][sel], cols["model depth"][sel] * 1000, "--", color=colour, lw=1.1)
        bottom.plot(cols["s"][sel], cols["experiment - model"][sel] * 1000, "-", color=colour, lw=1.1)
    top.set_ylabel("depth (mm)")
    top.set_title("%s: experiment (solid), model (dashed)" % title, fontsize=9)
    top.grid(alpha=0.3)
    top.legend(fontsize=7, ncol=2)
    bottom.axhline(0, color="0.5", lw=0.8)
    bottom.set_xlabel("distance along the line (m)")
    bottom.set_ylabel("experiment - model (mm)")
    bottom.grid(alpha=0.3)
    out = os.path.join(os.path.dirname(path), name + ".png")
    fig.savefig(out, dpi=100, bbox_inches="tight")
    plt.close(fig)
    return out


def main(out):
    written = []
    summary_path = os.path.join(out, "difference.csv")
    if os.path.exists(summary_path):
        summary = read(summary_path)
        if summary["instant"].size:
            written += [p for p in (difference_maps(out, summary), summary_plot(out, summary)) if p]
    for path in sorted(glob.glob(os.path.join(out, "line_*.csv")), key=lambda p: int(re.findall(r"\d+", p)[-1])):
        written.append(line_plot(path))
    for p in written:
        print(p)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
