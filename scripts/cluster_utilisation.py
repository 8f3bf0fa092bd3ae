#!/usr/bin/env python3
"""How many of a cluster-pair kernel's lanes would be pairs (performance.md, Next).

A cluster-pair force kernel (GROMACS' CPU scheme) evaluates a group of i
particles against a cluster of 8 particles that lie side by side in memory,
all lanes at once, for every cluster whose bounding box comes within the
support 2h of the group's. This counts, on the water column of the
benchmark dam break at dp = 0.013 m (its 31 x 50 x 23 lattice at t = 0,
jittered by 2 % of dp), the share of those lanes that are pairs
(0 < r < 2h, h = sqrt(3) dp), for clusters of 8 consecutive particles in
three orders: the solver's (cells of h, x fastest) and columns of h x h or
2dp x 2dp in (x, y), each sorted by z and cut into 8s (a short last
cluster padded with empty lanes). Groups of 1, 4 and 8 i particles (a
cluster's first 1, 4 or 8), 1500 groups drawn at random. Counts only:
nothing here runs the solver.
"""
import numpy as np

DP = 0.013
H = np.sqrt(3.0) * DP
SUPPORT = 2.0 * H
LANES = 8


def water_column(rng):
    nx, ny, nz = 31, 50, 23  # the benchmark's 35,650 water particles at dp 0.013
    grid = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij"), -1)
    x = grid.reshape(-1, 3) * DP
    return x + rng.normal(0.0, 0.02 * DP, x.shape)


def cell_order(x, cell):
    c = np.floor((x - x.min(0)) / cell).astype(int)
    dims = c.max(0) + 1
    linear = c[:, 0] + dims[0] * (c[:, 1] + dims[1] * c[:, 2])
    return x[np.argsort(linear, kind="stable")]


def column_order(x, width):
    c = np.floor((x[:, :2] - x[:, :2].min(0)) / width).astype(int)
    column = c[:, 0] + (c[:, 0].max() + 1) * c[:, 1]
    order = np.lexsort((x[:, 2], column))
    xs, column = x[order], column[order]
    clusters = []
    for col in np.unique(column):
        p = xs[column == col]
        for start in range(0, len(p), LANES):
            q = p[start:start + LANES]
            clusters.append(np.vstack([q, np.full((LANES - len(q), 3), np.nan)]))
    return np.vstack(clusters)


def utilisation(xs, group, draws, rng):
    """Pairs / computed lanes for groups of `group` i particles."""
    n = len(xs) // LANES
    clusters = xs[: n * LANES].reshape(n, LANES, 3)
    lo, hi = np.nanmin(clusters, 1), np.nanmax(clusters, 1)
    lanes = pairs = 0
    for c in rng.choice(n, draws, replace=False):
        i = clusters[c, :group]
        if np.isnan(i).any():
            continue
        gap = np.maximum(0.0, np.maximum(lo - i.max(0), i.min(0) - hi))
        near = np.flatnonzero((gap ** 2).sum(1) < SUPPORT ** 2)
        lanes += len(near) * LANES * group
        j = clusters[near].reshape(-1, 3)
        r2 = ((i[:, None, :] - j[None, :, :]) ** 2).sum(-1)
        pairs += int(np.sum((r2 > 0) & (r2 < SUPPORT ** 2)))
    return pairs / lanes


def main():
    rng = np.random.default_rng(1)
    x = water_column(rng)
    orders = [("cells of h, x fastest", cell_order(x, H)),
              ("columns of h x h, by z", column_order(x, H)),
              ("columns of 2dp x 2dp, by z", column_order(x, 2 * DP))]
    print(f"{len(x)} water particles, dp {DP} m, h = sqrt(3) dp; share of lanes that are pairs")
    print(f"{'order':30s} {'1 x 8':>6s} {'4 x 8':>6s} {'8 x 8':>6s}")
    for name, xs in orders:
        shares = [utilisation(xs, g, 1500, np.random.default_rng(2)) for g in (1, 4, 8)]
        print(f"{name:30s} " + " ".join(f"{100 * s:5.0f}%" for s in shares))


if __name__ == "__main__":
    main()
