"""The pictures of scripts/report.py that are cropped to where the water went:
the wave fronts as a grid of small frames, the animation of the flood, and the
hazard maps, each with the walls and the gate of the case drawn.

Every function returns HTML (an embedded picture and its caption) or "" when
the run folder lacks what it draws; a file that is there but not as damsph
writes it raises report_io.BadInput.
"""
import base64
import html
import io
import math
import os
import tempfile

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap, Normalize  # noqa: E402
from matplotlib.cm import ScalarMappable  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from report_io import NODATA, BadInput, read_grid, read_table, snapshot_path  # noqa: E402

DPI = 80          # every PNG of the page
GIF_DPI = 80      # the animation's frames
MAX_FRAMES = 20   # panels of the front grid
MAX_GIF_FRAMES = 120
CLASS_SCHEMES = [
    ("resba_loss", "RESBA vulnerability", [(0, "V0"), (30, "V30"), (70, "V70"), (100, "V100")]),
    ("clausen_clark_class", "Clausen & Clark (1990)",
     [(1, "inundation"), (2, "partial damage"), (3, "total destruction")]),
    ("arr2019_class", "ARR 2019 hazard", [(k, "H%d" % k) for k in range(1, 7)]),
    ("defra_class", "Defra FD2321 hazard", [(1, "low"), (2, "danger for some"), (3, "danger for most"),
                                            (4, "danger for all")]),
    ("swiss_intensity", "Swiss intensity", [(1, "low"), (2, "moderate"), (3, "high")]),
]
PALETTE = ["#2c7bb6", "#abd9e9", "#ffffbf", "#fdae61", "#d7191c", "#7b0000"]
ENVELOPES = [
    ("max_depth_prototype", "max depth", "m", "Blues"),
    ("max_speed_prototype", "max speed", "m/s", "viridis"),
    ("max_unit_discharge_prototype", "max u*y", "m2/s", "magma_r"),
    ("arrival_time_prototype", "arrival time", "s", "plasma"),
]


def embed(fig, caption, dpi=DPI):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    return embed_bytes(buf.getvalue(), "image/png", caption)


def embed_bytes(data, mime, caption):
    b64 = base64.b64encode(data).decode("ascii")
    return (f'<figure><img src="data:{mime};base64,{b64}" alt="{html.escape(caption)}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


# --- the case's walls and gate, seen from above ---------------------------------------------

class Geometry:
    """The walls (columns of fixed boundary particles taller than a floor)
    and the gate (moving boundary particles) of the first snapshot, seen from
    above: the (x, y) of their columns, drawn as squares of side dp."""

    def __init__(self, run):
        self.dp = None
        self.walls = np.zeros((0, 2))
        self.gate = np.zeros((0, 2))
        path = snapshot_path(run, 0)
        if path is None:
            return
        with h5py.File(path, "r") as f:
            self.dp = float(f["Header"].attrs["dp"])
            pos = f["Particles/position"][:]
            kind = f["Particles/kind"][:]
        if pos.ndim != 2 or pos.shape[1] != 3:
            return  # 2D: nothing to draw from above
        self.gate = self._columns(pos[kind == 2])[0]
        fixed = pos[kind == 1]
        if len(fixed) == 0:
            return
        # A wall is a column of boundary particles more than a floor thick:
        # its particles span more than 2.5 dp in z.
        xy, inverse = self._columns(fixed)
        zmin = np.full(len(xy), np.inf)
        zmax = np.full(len(xy), -np.inf)
        np.minimum.at(zmin, inverse, fixed[:, 2])
        np.maximum.at(zmax, inverse, fixed[:, 2])
        self.walls = xy[zmax - zmin > 2.5 * self.dp]

    def _columns(self, pos):
        """The distinct (x, y) of the particles (to a thousandth of dp) and
        each particle's column."""
        if len(pos) == 0:
            return np.zeros((0, 2)), np.zeros(0, dtype=int)
        keys = np.round(pos[:, :2] / (1e-3 * self.dp)).astype(np.int64)
        _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
        return pos[first, :2], inverse.ravel()

    def gate_extent(self):
        if len(self.gate) == 0:
            return None
        h = self.dp / 2
        return [self.gate[:, 0].min() - h, self.gate[:, 0].max() + h,
                self.gate[:, 1].min() - h, self.gate[:, 1].max() + h]

    def draw(self, ax, crop):
        h = (self.dp or 0) / 2
        for xy, colour in ((self.walls, "0.35"), (self.gate, "#d62728")):
            if len(xy) == 0:
                continue
            xy = xy[(xy[:, 0] > crop[0] - h) & (xy[:, 0] < crop[1] + h)
                    & (xy[:, 1] > crop[2] - h) & (xy[:, 1] < crop[3] + h)]
            squares = [[(x - h, y - h), (x + h, y - h), (x + h, y + h), (x - h, y + h)] for x, y in xy]
            ax.add_collection(PolyCollection(squares, facecolors=colour, edgecolors="none", zorder=3))


def crop_of(xs, ys, cell, geometry=None):
    """The box around the points (cell centres or front vertices, m), padded
    by 8 % of its size and two cells, holding the gate."""
    x0, x1 = float(np.min(xs)) - cell / 2, float(np.max(xs)) + cell / 2
    y0, y1 = float(np.min(ys)) - cell / 2, float(np.max(ys)) + cell / 2
    gate = geometry.gate_extent() if geometry else None
    if gate:
        x0, x1, y0, y1 = min(x0, gate[0]), max(x1, gate[1]), min(y0, gate[2]), max(y1, gate[3])
    pad = 0.08 * max(x1 - x0, y1 - y0) + 2 * cell
    return [x0 - pad, x1 + pad, y0 - pad, y1 + pad]


def crop_text(c):
    return f"x {c[0]:.2f} to {c[1]:.2f} m, y {c[2]:.2f} to {c[3]:.2f} m"


def panel_layout(n, crop, width=9.0, max_cols=4):
    """(rows, cols, panel width, panel height) in inches for n panels of the crop's shape."""
    aspect = (crop[1] - crop[0]) / max(crop[3] - crop[2], 1e-12)
    cols = max(1, min(n, max_cols, int(round(max_cols * 1.6 / max(aspect, 0.4))) or 1))
    if aspect > 2.5:
        cols = min(cols, 2)
    rows = int(math.ceil(n / cols))
    pw = width / cols
    ph = min(max(pw / aspect, 1.0), 4.0)
    return rows, cols, pw, ph


def setup_axes(ax, crop, title, small=True):
    ax.set_xlim(crop[0], crop[1])
    ax.set_ylim(crop[2], crop[3])
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=8 if small else 10)
    ax.tick_params(labelsize=6 if small else 8)


# --- wave fronts: a grid of small frames ----------------------------------------------------

def read_snapshot_fluid(path, crop):
    with h5py.File(path, "r") as f:
        t = float(f["Header"].attrs["time"])
        pos = f["Particles/position"][:]
        vel = f["Particles/velocity"][:]
        kind = f["Particles/kind"][:]
    keep = (kind == 0) & (pos[:, 0] >= crop[0]) & (pos[:, 0] <= crop[1]) & \
        (pos[:, 1] >= crop[2]) & (pos[:, 1] <= crop[3])
    order = np.argsort(pos[keep, 2])  # the top particles drawn last, as seen from above
    return t, pos[keep][order], np.linalg.norm(vel[keep][order], axis=1)


def front_grid(run, geometry):
    instants_csv = os.path.join(run, "front", "front_instants.csv")
    front_csv = os.path.join(run, "front", "front.csv")
    if not (os.path.exists(instants_csv) and os.path.exists(front_csv)):
        return ""
    inst = read_table(instants_csv)
    front = read_table(front_csv)
    numbers = [int(v) for v in inst.numbers("instant")]
    snapshot_of = dict(zip(numbers, (int(v) for v in inst.numbers("snapshot"))))
    f_inst = front.numbers("instant").astype(int)
    fx, fy, fpoly = front.numbers("x"), front.numbers("y"), front.numbers("polyline").astype(int)
    wet = [n for n in numbers if np.any(f_inst == n)]
    dry = [n for n in numbers if n not in wet]
    if not wet:
        return (f"<p>None of the {len(numbers)} instants of <code>front/front_instants.csv</code> "
                "has water on the plain: no front to draw.</p>")
    shown = wet if len(wet) <= MAX_FRAMES else \
        [wet[k] for k in np.unique(np.linspace(0, len(wet) - 1, MAX_FRAMES).round().astype(int))]
    cell = geometry.dp or 0.01
    sel = np.isin(f_inst, shown)
    crop = crop_of(fx[sel], fy[sel], cell, geometry)
    frames = []
    for n in shown:
        path = snapshot_path(run, snapshot_of[n])
        if path is None:
            raise BadInput(f"{instants_csv}: instant {n} names snapshot {snapshot_of[n]}, "
                           f"which is not in {os.path.join(run, 'snapshots')}")
        frames.append((n,) + read_snapshot_fluid(path, crop))
    vmax = max([np.percentile(s, 99) for _, _, _, s in frames if len(s)] + [1e-6])
    norm = Normalize(0, vmax)
    rows, cols, pw, ph = panel_layout(len(frames), crop, max_cols=5)
    fig, axes = plt.subplots(rows, cols, figsize=(cols * pw, rows * ph + 0.6), squeeze=False,
                             sharex=True, sharey=True, layout="constrained")
    for ax in axes.ravel()[len(frames):]:
        ax.set_visible(False)
    for ax, (n, t, pos, speed) in zip(axes.ravel(), frames):
        ax.scatter(pos[:, 0], pos[:, 1], s=1.2, c=speed, cmap="viridis", norm=norm, linewidths=0,
                   rasterized=True)
        here = f_inst == n
        for p in np.unique(fpoly[here]):
            s = here & (fpoly == p)
            ax.plot(fx[s], fy[s], "k-", lw=0.7)
        geometry.draw(ax, crop)
        setup_axes(ax, crop, f"t = {t:.3f} s")
    fig.colorbar(ScalarMappable(norm, "viridis"), ax=axes.ravel().tolist(), label="speed (m/s)",
                 shrink=0.6, aspect=30)
    skipped = ""
    if dry:
        last_dry = max(float(inst.numbers("snapshot time")[numbers.index(n)]) for n in dry)
        skipped = (f" The {len(dry)} instant{'s' if len(dry) > 1 else ''} without water on the plain "
                   f"(up to t = {last_dry:.3f} s) {'are' if len(dry) > 1 else 'is'} left out.")
    thinned = f" Every {len(wet) / len(shown):.1f}th of the {len(wet)} wet instants is shown." \
        if len(shown) < len(wet) else ""
    caption = (f"Wave front (black, front/front.csv) and fluid particles coloured by speed at "
               f"{len(shown)} of {len(numbers)} instants, cropped to the wetted extent ({crop_text(crop)}); "
               f"walls grey, gate red.{skipped}{thinned}")
    return embed(fig, caption)


# --- the flood over the plain, animated -------------------------------------------------------

def flood_animation(run, geometry, fallback_crop=None):
    """A GIF of the depth maps of `damsph depth` (depth/instants, one frame
    per mapped instant); without them, of the fluid particles coloured by
    speed, one frame per snapshot."""
    files = sorted(f for f in os.listdir(os.path.join(run, "depth", "instants"))
                   if f.startswith("depth_") and f.endswith(".csv")) \
        if os.path.isdir(os.path.join(run, "depth", "instants")) else []
    snapshots = sorted(f for f in os.listdir(os.path.join(run, "snapshots"))
                       if f.startswith("part_") and f.endswith(".h5"))
    if len(files) >= 2:
        return _depth_animation(run, geometry, files, len(snapshots))
    if fallback_crop is None or len(snapshots) < 2:
        return ""
    return _particle_animation(run, geometry, snapshots, fallback_crop)


def _frames_subset(items):
    if len(items) <= MAX_GIF_FRAMES:
        return items
    return [items[k] for k in np.unique(np.linspace(0, len(items) - 1, MAX_GIF_FRAMES).round().astype(int))]


def _write_gif(fig, draw, count, fps):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "flood.gif")
        FuncAnimation(fig, draw, frames=count).save(path, writer=PillowWriter(fps=fps), dpi=GIF_DPI)
        plt.close(fig)
        with open(path, "rb") as f:
            return f.read()


def _depth_animation(run, geometry, files, snapshot_count):
    frames = _frames_subset(files)
    grids = []
    for name in frames:
        xs, ys, cols = read_grid(os.path.join(run, "depth", "instants", name), ["depth"])
        number = int(name[len("depth_"):-len(".csv")])
        path = snapshot_path(run, number)
        t = None
        if path:
            with h5py.File(path, "r") as f:
                t = float(f["Header"].attrs["time"])
        grids.append((t, number, cols["depth"]))
    cell = xs[1] - xs[0] if len(xs) > 1 else (geometry.dp or 0.01)
    wet_depth = geometry.dp or cell  # damsph depth's default --wet-depth: one dp
    envelope = os.path.join(run, "depth", "envelope.csv")
    if os.path.exists(envelope):
        exs, eys, e = read_grid(envelope, ["arrival_time"])
        wet = ~np.isnan(e["arrival_time"])
        gx, gy = np.meshgrid(exs, eys)
    else:
        wet = np.any([g > wet_depth for _, _, g in grids], axis=0)
        gx, gy = np.meshgrid(xs, ys)
    if not np.any(wet):
        return "<p>The depth maps (depth/instants) are dry at every instant: nothing to animate.</p>"
    crop = crop_of(gx[wet], gy[wet], cell, geometry)
    vmax = max(float(np.nanmax(g)) for _, _, g in grids)
    extent = [xs[0] - cell / 2, xs[-1] + cell / 2, ys[0] - cell / 2, ys[-1] + cell / 2]
    fig, ax = plt.subplots(figsize=_gif_size(crop), layout="constrained")
    image = ax.imshow(np.full_like(grids[0][2], np.nan), origin="lower", extent=extent, cmap="Blues",
                      vmin=0, vmax=max(vmax, 1e-6), interpolation="nearest")
    geometry.draw(ax, crop)
    setup_axes(ax, crop, "")
    fig.colorbar(image, ax=ax, label="depth (m)", shrink=0.8)

    def draw(k):
        t, number, depth = grids[k]
        image.set_data(np.where(depth > wet_depth, depth, np.nan))
        ax.set_title(f"t = {t:.3f} s" if t is not None else f"snapshot {number}", fontsize=9)
        return (image,)

    data = _write_gif(fig, draw, len(grids), fps=5)
    missing = snapshot_count - len(files)
    note = (f" {missing} of the run's {snapshot_count} snapshots have no map (damsph depth --times):"
            " map every snapshot for one frame per output instant.") if missing > 0 else ""
    caption = (f"The flood over the plain: water depth of damsph depth (depth/instants/depth_NNNN.csv), "
               f"{len(grids)} frames, one per mapped output instant, at 5 frames/s; cells deeper than "
               f"{wet_depth:g} m; cropped to the wetted extent ({crop_text(crop)}); walls grey, gate red.{note}")
    if len(frames) < len(files):
        caption += f" ({len(files)} maps thinned to {len(frames)} frames.)"
    return embed_bytes(data, "image/gif", caption)


def _particle_animation(run, geometry, snapshots, crop):
    frames = _frames_subset(snapshots)
    data = [read_snapshot_fluid(os.path.join(run, "snapshots", s), crop) for s in frames]
    vmax = max([np.percentile(s, 99) for _, _, s in data if len(s)] + [1e-6])
    fig, ax = plt.subplots(figsize=_gif_size(crop), layout="constrained")
    scatter = ax.scatter([], [], s=1.0, c=[], cmap="viridis", vmin=0, vmax=vmax, linewidths=0)
    geometry.draw(ax, crop)
    setup_axes(ax, crop, "")
    fig.colorbar(scatter, ax=ax, label="speed (m/s)", shrink=0.8)

    def draw(k):
        t, pos, speed = data[k]
        scatter.set_offsets(pos[:, :2])
        scatter.set_array(speed)
        ax.set_title(f"t = {t:.3f} s", fontsize=9)
        return (scatter,)

    gif = _write_gif(fig, draw, len(data), fps=5)
    caption = (f"The flood: fluid particles coloured by speed, {len(data)} frames, one per snapshot, at "
               f"5 frames/s, cropped to the wetted extent ({crop_text(crop)}); walls grey, gate red. "
               "(Depth maps at every snapshot, damsph depth RUN, would animate the depth instead.)")
    return embed_bytes(gif, "image/gif", caption)


def _gif_size(crop):
    aspect = (crop[1] - crop[0]) / max(crop[3] - crop[2], 1e-12)
    w = 6.0
    return (w, min(max(w / aspect, 1.6), 6.0) + 0.4)


# --- hazard maps ------------------------------------------------------------------------------

def hazard_crop(run, geometry):
    path = os.path.join(run, "hazard", "hazard_envelope.csv")
    if not os.path.exists(path):
        return None
    xs, ys, cols = read_grid(path, ["arrival_time_model"])
    wet = ~np.isnan(cols["arrival_time_model"])
    if not np.any(wet):
        return None
    gx, gy = np.meshgrid(xs, ys)
    return crop_of(gx[wet], gy[wet], xs[1] - xs[0] if len(xs) > 1 else 0.01, geometry)


def hazard_maps(run, geometry, points):
    """Two figures: the classes of every convention, and the prototype
    envelopes; `points` [(name, x, y)] are marked on both."""
    path = os.path.join(run, "hazard", "hazard_envelope.csv")
    if not os.path.exists(path):
        return ""
    names = [n for n, _, _ in CLASS_SCHEMES] + [n for n, _, _, _ in ENVELOPES]
    xs, ys, cols = read_grid(path, names)
    crop = hazard_crop(run, geometry)
    if crop is None:
        return "<p>No cell of hazard/hazard_envelope.csv was ever wet: no map to draw.</p>"
    cell = xs[1] - xs[0] if len(xs) > 1 else 0.01
    extent = [xs[0] - cell / 2, xs[-1] + cell / 2, ys[0] - cell / 2, ys[-1] + cell / 2]

    def mark(ax):
        for name, x, y in points:
            ax.plot([x], [y], "k+", ms=6, mew=1.2, zorder=4)
            ax.annotate(name, (x, y), textcoords="offset points", xytext=(3, 3), fontsize=6, zorder=4)

    out = ""
    rows, ncols, pw, ph = panel_layout(len(CLASS_SCHEMES), crop, width=10, max_cols=3)
    fig, axes = plt.subplots(rows, ncols, figsize=(ncols * pw, rows * ph + 0.4), squeeze=False,
                             layout="constrained")
    for ax in axes.ravel()[len(CLASS_SCHEMES):]:
        ax.set_visible(False)
    for ax, (name, title, classes) in zip(axes.ravel(), CLASS_SCHEMES):
        codes = [c for c, _ in classes]
        colours = PALETTE[:len(codes)] if len(codes) > 4 else [PALETTE[i] for i in (0, 2, 3, 4)][:len(codes)]
        bounds = [codes[0] - 0.5] + [(a + b) / 2 for a, b in zip(codes, codes[1:])] + [codes[-1] + 0.5]
        norm, cmap = BoundaryNorm(bounds, len(colours)), ListedColormap(colours)
        ax.imshow(cols[name], origin="lower", extent=extent, cmap=cmap, norm=norm, interpolation="nearest")
        geometry.draw(ax, crop)
        mark(ax)
        setup_axes(ax, crop, title)
        ax.legend(handles=[Patch(color=c, label=label) for c, (_, label) in zip(colours, classes)][::-1],
                  loc="upper left", bbox_to_anchor=(1.01, 1), fontsize=6, frameon=False, handlelength=1)
    out += embed(fig, f"Hazard classes of the envelopes (hazard/hazard_envelope.csv), cropped to where the water "
                      f"went ({crop_text(crop)}, model coordinates; white: never wet); walls grey, gate red, "
                      f"points of interest +.")
    rows, ncols, pw, ph = panel_layout(len(ENVELOPES), crop, width=10, max_cols=2)
    fig, axes = plt.subplots(rows, ncols, figsize=(ncols * pw, rows * ph + 0.4), squeeze=False,
                             layout="constrained")
    for ax in axes.ravel()[len(ENVELOPES):]:
        ax.set_visible(False)
    for ax, (name, title, unit, cmap) in zip(axes.ravel(), ENVELOPES):
        image = ax.imshow(cols[name], origin="lower", extent=extent, cmap=cmap, interpolation="nearest")
        geometry.draw(ax, crop)
        mark(ax)
        setup_axes(ax, crop, f"{title}, prototype")
        bar = fig.colorbar(image, ax=ax, shrink=0.9, aspect=15)
        bar.set_label(f"{title} ({unit})", fontsize=7)
        bar.ax.tick_params(labelsize=6)
    out += embed(fig, "Prototype envelopes (hazard/hazard_envelope.csv), same crop, model coordinates.")
    return out


__all__ = ["Geometry", "front_grid", "flood_animation", "hazard_maps", "hazard_crop", "embed", "embed_bytes",
           "NODATA"]
