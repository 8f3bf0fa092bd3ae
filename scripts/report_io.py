"""Reading a damsph run folder for scripts/report.py: damsph's CSV files
('#' comment lines, a header whose names carry units in brackets, "time [s]";
-9999 for "no data") and the snapshots. A file that is there but not as damsph
writes it raises BadInput, naming the file and what is wrong.
"""
import csv
import os

import numpy as np

NODATA = -9999.0


class BadInput(Exception):
    """A file of the run folder is not as damsph writes it."""


def read_csv(path):
    """(header, rows) of a damsph CSV; rows as lists of strings."""
    with open(path, newline="") as f:
        lines = [ln for ln in f if not ln.startswith("#") and ln.strip()]
    reader = csv.reader(lines)
    header = next(reader, [])
    return header, [r for r in reader]


def read_resolved(path):
    """The settings of a run's resolved.txt (`key = value` lines; '#' lines
    and blank ones skipped) as a dict of strings."""
    values = {}
    with open(path) as f:
        for line in f:
            if "=" in line and not line.startswith("#"):
                key, value = line.split("=", 1)
                values[key.strip()] = value.strip()
    return values


def bare(name):
    """'time [s]' -> 'time'."""
    return name.split(" [")[0].strip()


class Table:
    """A damsph CSV; columns looked up by their names without units."""

    def __init__(self, path):
        self.path = path
        self.header, self.rows = read_csv(path)
        if not self.header:
            raise BadInput(f"{path}: empty (no header line)")
        self.names = [bare(h) for h in self.header]
        for k, r in enumerate(self.rows):
            if len(r) < len(self.header) - 1 or len(r) > len(self.header):
                # (damsph leaves an empty last cell without its comma)
                raise BadInput(f"{path}: row {k + 1} has {len(r)} cells, the header {len(self.header)}")

    def has(self, name):
        return name in self.names

    def index(self, name):
        if name not in self.names:
            raise BadInput(f"{self.path}: no column '{name}' (it has: {', '.join(self.header)})")
        return self.names.index(name)

    def unit(self, name):
        h = self.header[self.index(name)]
        return h[h.find("[") + 1:h.rfind("]")] if "[" in h else ""

    def text(self, name):
        k = self.index(name)
        return [r[k] if k < len(r) else "" for r in self.rows]

    def numbers(self, name):
        out = []
        for k, v in enumerate(self.text(name)):
            try:
                out.append(float(v))
            except ValueError:
                raise BadInput(f"{self.path}: row {k + 1}, column '{name}': '{v}' is not a number") from None
        return np.array(out, dtype=float)


def read_table(path):
    return Table(path)


def read_grid(path, names):
    """(xs, ys, {name: 2D array [iy, ix]}) of a raster CSV of damsph depth /
    hazard (cells in rows from the south-west, x fastest); NaN for -9999."""
    t = Table(path)
    x, y = t.numbers("x"), t.numbers("y")
    xs, ys = np.unique(x), np.unique(y)
    if len(xs) * len(ys) != len(x):
        raise BadInput(f"{path}: {len(x)} rows are not a grid of {len(xs)} x {len(ys)} cells")
    ix, iy = np.searchsorted(xs, x), np.searchsorted(ys, y)
    out = {}
    for name in names:
        v = t.numbers(name)
        z = np.full((len(ys), len(xs)), np.nan)
        z[iy, ix] = np.where(v == NODATA, np.nan, v)
        out[name] = z
    return xs, ys, out


def snapshot_path(run, number):
    """RUN/snapshots/part_NNNN.h5, or None where there is none."""
    p = os.path.join(run, "snapshots", f"part_{number:04d}.h5")
    return p if os.path.exists(p) else None


def numeric_or_none(header, rows):
    """{name: float array} of the columns that parse as numbers (others left out)."""
    cols = {}
    for k, name in enumerate(header):
        try:
            cols[name] = np.array([float(r[k]) if r[k] != "" else np.nan for r in rows])
        except (ValueError, IndexError):
            pass
    return cols
