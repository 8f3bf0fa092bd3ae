#!/usr/bin/python3
"""PNG of one `damsph validate` case: reads OUT/<case>.csv (T, Z_data, Z_dbc,
Z_mdbc: the measured surge front against the DBC and mDBC runs; or t, x,
depth_exact, depth_dbc, depth_mdbc: dam-break depth profiles; or t and
h_data_G, h_dbc_G, h_mdbc_G per gauge G: measured and simulated water
heights) and draws it.

Usage: /usr/bin/python3 scripts/plot_validation.py CASE.csv OUT.png TITLE
(damsph validate runs it itself unless --no-plot; needs numpy and
matplotlib, Debian python3-numpy and python3-matplotlib.)
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    path, out, title = sys.argv[1:4]
    with open(path) as f:
        comment = f.readline().lstrip("# ").strip()
    d = np.genfromtxt(path, delimiter=",", skip_header=1, names=True)
    if "depth_exact" in d.dtype.names:
        return profiles(d, out, title, comment)
    if any(n.startswith("h_data_") for n in d.dtype.names):
        return heights(d, out, title, comment)
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.plot(d["T"], d["Z_data"], "ko", label="experiment")
    for key, style, label in (("Z_dbc", "C3--", "DBC"), ("Z_mdbc", "C0-", "mDBC")):
        rms = np.sqrt(np.mean((d[key] - d["Z_data"]) ** 2))
        ax.plot(d["T"], d[key], style, label=f"{label} (RMS {rms:.3f})")
    ax.set_xlabel("T")
    ax.set_ylabel("Z")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.text(0.01, 0.01, comment[:110], fontsize=6)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(out, dpi=120)


def profiles(d, out, title, comment):
    """Dam-break depth profiles: the analytical one and both runs per time."""
    fig, ax = plt.subplots(figsize=(7.2, 4.2))
    for k, t in enumerate(np.unique(d["t"])):
        m = d["t"] == t
        ax.plot(d["x"][m], d["depth_exact"][m], "k-", lw=1, label="analytical" if k == 0 else None)
        ax.plot(d["x"][m], d["depth_dbc"][m], "C3--", lw=1, label="DBC" if k == 0 else None)
        ax.plot(d["x"][m], d["depth_mdbc"][m], "C0-", lw=1, label="mDBC" if k == 0 else None)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("depth [m]")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.text(0.01, 0.01, comment[:120], fontsize=6)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(out, dpi=120)


def heights(d, out, title, comment):
    """Water heights: one panel per gauge, the data and both runs against t."""
    gauges = [n[len("h_data_"):] for n in d.dtype.names if n.startswith("h_data_")]
    fig, axes = plt.subplots(len(gauges), 1, figsize=(7.2, 2.2 * len(gauges) + 0.6), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, g in zip(axes, gauges):
        data = d["h_data_" + g]
        ax.plot(d["t"], data, "k-", lw=1, label="experiment")
        for key, style, label in (("h_dbc_", "C3--", "DBC"), ("h_mdbc_", "C0-", "mDBC")):
            rms = np.sqrt(np.mean((d[key + g] - data) ** 2))
            ax.plot(d["t"], d[key + g], style, lw=1, label=f"{label} (RMS {rms:.3f} m)")
        ax.set_ylabel(f"{g}: h [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left")
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title(title, fontsize=10)
    fig.text(0.01, 0.005, comment[:130], fontsize=6)
    fig.tight_layout(rect=(0, 0.02, 1, 1))
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
