#!/usr/bin/python3
"""One self-contained HTML page for a damsph run. It opens with a summary
(the run, the water released through the breach, the points of interest,
the wetted area per hazard class), every number a link to the CSV it comes
from; then the flood animated, the hazard maps and the wave fronts cropped
to where the water went, the discharge, gauges, sectors, and the case and
run in detail. Pictures are embedded (base64), so the page can be mailed or
archived alone; the CSV links are relative, so they work beside the run
folder.

Usage: scripts/report.py RUN_DIR [OUT.html]      (default RUN_DIR/report.html)

It also writes the summary as OUT_summary.csv (beside OUT.html; columns
quantity, value, unit, source, text: the number at full precision, its unit,
the CSV it comes from relative to RUN_DIR, and the text the page shows).

It only presents what exists: a section whose files are absent says which
command makes them. A file that is there but not as damsph writes it is an
error (exit status 3) naming the file.
"""
import csv
import glob
import html
import io
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_io import NODATA, BadInput, Table, numeric_or_none, read_csv, read_resolved  # noqa: E402
from report_figures import (Geometry, embed, embed_bytes, flood_animation, front_grid,  # noqa: E402
                            hazard_crop, hazard_maps)

EXIT_BAD_INPUT = 3
SCHEMES = [("resba", "RESBA"), ("clausen_clark", "Clausen & Clark"), ("arr2019", "ARR 2019"),
           ("defra", "Defra"), ("swiss", "Swiss")]


def fmt(v, digits=3):
    """A number as the page shows it: `digits` significant digits, thousands
    grouped, no exponent from 0.001 up."""
    if v == 0:
        return "0"
    a = abs(v)
    if a >= 10 ** digits:
        return f"{v:,.0f}"
    if a >= 0.001:
        return f"{v:.{digits}g}"
    return f"{v:.{digits - 1}e}"


def natural(path):
    """G2 before G10."""
    name = os.path.splitext(os.path.basename(path))[0]
    m = re.fullmatch(r"(.*?)(\d+)", name)
    return (m.group(1), int(m.group(2)), name) if m else (name, -1, name)


# --- the summary --------------------------------------------------------------------------------

class Summary:
    """The numbers of the summary, each with its unit and source CSV: the page
    shows them as links, OUT_summary.csv lists them for machines (and tests)."""

    def __init__(self, run, html_dir):
        self.run, self.html_dir = run, html_dir
        self.rows = []

    def add(self, quantity, value, unit, source, text=None, digits=3):
        """Records a quantity and returns its HTML: the text, a link to the source."""
        if text is None:
            text = fmt(value, digits) if isinstance(value, float) else \
                f"{value:,}" if isinstance(value, int) else str(value)
        self.rows.append({"quantity": quantity, "value": value, "unit": unit, "source": source, "text": text})
        href = os.path.relpath(os.path.join(self.run, source), self.html_dir)
        return (f'<a class=n data-q="{html.escape(quantity)}" href="{html.escape(href)}">'
                f"{html.escape(text)}</a>")

    def write(self, path):
        tmp = path + f".tmp.{os.getpid()}"
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["quantity", "value", "unit", "source", "text"])
            for r in self.rows:
                v = r["value"]
                w.writerow([r["quantity"], repr(v) if isinstance(v, float) else v, r["unit"], r["source"], r["text"]])
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)


def table(header, rows):
    out = ["<table><tr>" + "".join(f"<th>{h}</th>" for h in header) + "</tr>"]
    out += ["<tr>" + "".join(f"<td>{c}</td>" for c in r) + "</tr>" for r in rows]
    return "\n".join(out) + "</table>"


def wall_time(wall):
    """Seconds of all sessions: steps.csv's wall clock restarts at each resume."""
    if len(wall) == 0:
        return 0.0
    total, last = 0.0, wall[0]
    for w in wall[1:]:
        if w < last:
            total += last
        last = w
    return float(total + last)


def summary_run(run, s, header):
    items = []
    if header is not None:
        items.append(f"<b>{html.escape(str(header['case_name']))}</b>, {int(header['dimension'])}D")
    resolved = os.path.join(run, "resolved.txt")
    if os.path.exists(resolved):
        dp = read_resolved(resolved).get("dp")
        if dp is not None:
            try:
                items.append("dp = " + s.add("run.dp", float(dp), "m", "resolved.txt") + " m")
            except ValueError:
                raise BadInput(f"{resolved}: dp = '{dp}' is not a number") from None
    steps_csv = os.path.join(run, "steps.csv")
    if os.path.exists(steps_csv):
        t = Table(steps_csv)
        if t.rows:
            src = "steps.csv"
            items.append(s.add("run.particles", int(t.numbers("particles")[-1]), "", src) + " particles")
            items.append(s.add("run.simulated_time", float(t.numbers("time")[-1]), "s", src) + " s simulated in "
                         + s.add("run.steps", int(t.numbers("step")[-1]), "", src) + " steps")
            items.append(s.add("run.wall_time", wall_time(t.numbers("wall")), "s", src) + " s wall clock"
                         + " (all sessions)")
            items.append(s.add("run.excluded", int(t.numbers("excluded")[-1]), "", src)
                         + " fluid particles excluded")
    else:
        items.append("no steps.csv: the run has not started")
    return "<p>Run: " + "; ".join(items) + ".</p>"


def summary_breach(run, s):
    path = os.path.join(run, "flow", "flow_breach.csv")
    if not os.path.exists(path):
        return ("<p class=missing>Water released: not computed (run <code>damsph flow RUN --boxes FILE</code> "
                "with a box named <code>breach</code>, e.g. cases/turin-flat.boxes).</p>")
    t = Table(path)
    time, q = t.numbers("time"), t.numbers("inflow")
    if len(time) == 0:
        raise BadInput(f"{path}: no rows")
    volume = float(np.sum(q[1:] * np.diff(time)))
    k = int(np.argmax(q))
    src = "flow/flow_breach.csv"
    return ("<p>Through the breach (flow box <code>breach</code>, model scale): "
            + s.add("breach.volume_released", volume, "m3", src) + " m³ released by t = "
            + s.add("breach.end_time", float(time[-1]), "s", src) + " s (inflow × interval, summed); peak discharge "
            + s.add("breach.peak_discharge", float(q[k]), "m3/s", src) + " m³/s at t = "
            + s.add("breach.peak_time", float(time[k]), "s", src)
            + " s (averaged over the output interval).</p>")


POINT_NUMBERS = [("arrival_time", "arrival", "s"), ("max_depth", "max depth", "m"),
                 ("max_speed", "max speed", "m/s"), ("max_unit_discharge", "max u*y", "m2/s")]


def summary_points(run, s):
    path = os.path.join(run, "hazard", "points_envelope.csv")
    if not os.path.exists(path):
        return ("<p class=missing>Points of interest: not computed (run <code>damsph hazard RUN --point X,Y</code>; "
                "it writes hazard/points_envelope.csv).</p>", [])
    t = Table(path)
    src = "hazard/points_envelope.csv"
    head = ["point", "x, y (m)"] + [f"{label} ({unit})<br><small>model / prototype</small>"
                                     for _, label, unit in POINT_NUMBERS] + [html.escape(label) for _, label in SCHEMES]
    rows, points = [], []
    for r in range(len(t.rows)):
        name = t.text("point")[r]
        q = f"point.{name}."
        x, y = float(t.numbers("x_model")[r]), float(t.numbers("y_model")[r])
        points.append((name, x, y))
        cells = [html.escape(name), s.add(q + "x_model", x, "m", src) + ", " + s.add(q + "y_model", y, "m", src)]
        for key, _, unit in POINT_NUMBERS:
            pair = []
            for scale in ("model", "prototype"):
                column = f"{key}_{scale}"
                v = float(t.numbers(column)[r])
                pair.append(s.add(q + column, v, unit, src, "dry" if v == NODATA else None))
            cells.append(" / ".join(pair))
        for key, _ in SCHEMES:
            cells.append(s.add(q + key, t.text(key)[r], "", src))
        rows.append(cells)
    note = ("<p>Maxima over every snapshot (as the maps); the classes are those of the maxima, prototype "
            "scale; “dry”: never deeper than the wet depth.</p>")
    return "<h3>Points of interest</h3>" + table(head, rows) + note, points


def summary_gauges(run, s):
    """The case's in-run gauges: water levels (highest, lowest, last) and, for
    velocity gauges, the first wet instant and the highest horizontal speed while wet."""
    levels, speeds = [], []
    for path in sorted(glob.glob(os.path.join(run, "gauges", "*.csv")), key=natural):
        t = Table(path)
        if not t.rows:
            continue
        name = os.path.splitext(os.path.basename(path))[0]
        src, q = os.path.relpath(path, run), f"gauge.{name}."
        level = "swl_z" if t.has("swl_z") else "zmax" if t.has("zmax") else None
        if level:
            z = t.numbers(level)
            where = (s.add(q + "x", float(t.numbers("swl_x")[0]), "m", src) + ", "
                     + s.add(q + "y", float(t.numbers("swl_y")[0]), "m", src)) if t.has("swl_x") else ""
            levels.append([html.escape(name), where] + [s.add(q + key, float(v), "m", src, digits=4) for key, v in
                          (("max_level", z.max()), ("min_level", z.min()), ("last_level", z[-1]))])
        elif t.has("vx") and t.has("wet"):
            wet = t.numbers("wet") > 0.5
            speed = np.hypot(t.numbers("vx"), t.numbers("vy"))
            first = float(t.numbers("time")[np.argmax(wet)]) if wet.any() else NODATA
            top = float(speed[wet].max()) if wet.any() else NODATA
            speeds.append([html.escape(name), s.add(q + "arrival_time", first, "s", src, "dry" if not wet.any() else None),
                           s.add(q + "max_speed", top, "m/s", src, "dry" if not wet.any() else None)])
    out = ""
    if levels:  # folded: reservoir levels are a detail beside the flood's numbers
        out += (f"<details><summary>Gauges of the case: water level at {len(levels)} gauges (m)</summary>"
                + table(["gauge", "x, y (m)", "highest", "lowest", "last"], levels) + "</details>")
    if speeds:
        out += ("<h3>Gauges of the case: velocity</h3>"
                + table(["gauge", "first wet (s)", "max horizontal speed while wet (m/s)"], speeds))
    return out


def summary_areas(run, s):
    path = os.path.join(run, "hazard", "areas.csv")
    if not os.path.exists(path):
        return "<p class=missing>Wetted area per hazard class: not computed (run <code>damsph hazard RUN</code>).</p>"
    t = Table(path)
    src = "hazard/areas.csv"
    scheme, name = t.text("scheme"), t.text("class")
    cells = t.numbers("cells")
    am, ap = t.numbers("area_model"), t.numbers("area_prototype")
    try:
        w = scheme.index("wetted")
    except ValueError:
        raise BadInput(f"{path}: no row 'wetted'") from None
    out = ("<h3>Wetted area per hazard class</h3><p>Wetted (ever deeper than the wet depth): "
           + s.add("area.wetted.model", float(am[w]), "m2", src) + " m² model, "
           + s.add("area.wetted.prototype", float(ap[w]), "m2", src) + " m² prototype.</p>")
    rows, empty = [], 0
    for key, label in SCHEMES:
        parts = []
        for k in range(len(scheme)):
            if scheme[k] != key:
                continue
            if cells[k] == 0:
                empty += 1
                continue
            q = f"area.{key}.{name[k]}."
            share = 100 * cells[k] / cells[w] if cells[w] else 0.0
            parts.append(f"<b>{html.escape(name[k])}</b> " + s.add(q + "prototype", float(ap[k]), "m2", src)
                         + " m² (" + s.add(q + "model", float(am[k]), "m2", src) + " m² model, "
                         + s.add(q + "share", float(share), "%", src) + " %)")
        rows.append([html.escape(label), "; ".join(parts) or "none"])
    out += table(["convention", "class: area prototype (model, share of the wetted area)"], rows)
    if empty:
        out += f"<p>{empty} classes cover no cell and are left out.</p>"
    return out


def summary_html(run, s, header):
    points_html, points = summary_points(run, s)
    body = (summary_run(run, s, header) + summary_breach(run, s) + points_html + summary_areas(run, s)
            + summary_gauges(run, s))
    body += ("<p class=note>Every number links to the CSV it comes from; "
             "the same numbers, at full precision, are in the summary CSV beside this page.</p>")
    return body, points


# --- the other sections --------------------------------------------------------------------------

def png_html(path, caption, max_width=1000):
    """A PNG of another damsph job, scaled down to max_width pixels."""
    with open(path, "rb") as f:
        data = f.read()
    try:
        from PIL import Image
        img = Image.open(io.BytesIO(data))
        if img.width > max_width:
            img = img.resize((max_width, round(img.height * max_width / img.width)), Image.LANCZOS)
            buf = io.BytesIO()
            img.save(buf, format="PNG", optimize=True)
            data = buf.getvalue()
    except ImportError:
        pass
    return embed_bytes(data, "image/png", caption)


def plot_gauges(paths):
    """The in-run gauges: water levels (swl, maxz) on one plot, the others one each."""
    levels, others = [], []
    for p in paths:
        header, rows = read_csv(p)
        cols = numeric_or_none(header, rows)
        name = os.path.splitext(os.path.basename(p))[0]
        level = next((h for h in header if h.startswith("swl_z") or h.startswith("zmax")), None)
        if level and header and header[0] in cols and level in cols:
            levels.append((name, cols[header[0]], cols[level]))
        elif len(header) > 1 and header[0] in cols and rows:
            others.append((name, header, cols))
    out = ""
    if levels:
        fig, ax = plt.subplots(figsize=(8, 3.4), layout="constrained")
        for name, t, z in levels:
            ax.plot(t, z, lw=1.0, label=name)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("water level (m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=6)
        out += embed(fig, f"Water level at the {len(levels)} level gauges (gauges/*.csv)")
    for name, header, cols in others:
        fig, ax = plt.subplots(figsize=(8, 2.6), layout="constrained")
        for h in header[1:]:
            if h in cols:
                ax.plot(cols[header[0]], cols[h], lw=1.0, label=h)
        ax.set_xlabel(header[0])
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=4)
        out += embed(fig, f"Gauge {name}")
    return out


def plot_flows(paths):
    """Volume in each flow box and the discharge into it, two panels of one figure."""
    boxes = []
    for p in paths:
        t = Table(p)
        boxes.append((os.path.basename(p)[5:-4], t.numbers("time"), t.numbers("volume"), t.numbers("inflow"),
                      t.numbers("outflow")))
    if not boxes:
        return ""
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3), layout="constrained")
    for name, t, v, qin, qout in boxes:
        a.plot(t, v, lw=1.2, label=name)
        line, = b.plot(t, qin, lw=1.2, label=f"{name}: in")
        b.plot(t, qout, lw=0.8, ls="--", color=line.get_color(), label=f"{name}: out")
    a.set_ylabel("volume in the box (m³)")
    b.set_ylabel("discharge (m³/s)")
    for ax in (a, b):
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    return embed(fig, "Flow boxes: the fluid volume in each box and the discharge into and out of it, "
                      "between snapshots (" + ", ".join(f"flow/flow_{n}.csv" for n, *_ in boxes) + ")")


def plot_fronts(path, geometry, crop):
    """The fronts of up to eight instants on one plan (isochrones)."""
    t = Table(path)
    inst, line, x, y = t.numbers("instant"), t.numbers("polyline"), t.numbers("x"), t.numbers("y")
    instants = np.unique(inst)
    if len(instants) == 0:
        return ""
    chosen = instants[np.unique(np.linspace(0, len(instants) - 1, min(8, len(instants))).astype(int))]
    fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
    cmap = plt.get_cmap("plasma")
    times = t.numbers("time")
    for k, n in enumerate(chosen):
        sel = inst == n
        for j, pl in enumerate(np.unique(line[sel])):
            s = sel & (line == pl)
            ax.plot(x[s], y[s], color=cmap(k / max(1, len(chosen) - 1)), lw=1,
                    label=f"t = {times[sel][0]:.3f} s" if j == 0 else None)
    if crop is not None:
        geometry.draw(ax, crop)
        ax.set_xlim(crop[0], crop[1])
        ax.set_ylim(crop[2], crop[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=7, loc="best")
    return embed(fig, "The front at up to eight instants (front/front.csv)")


def snapshot_views(snaps):
    """The first and the last snapshot side by side: from above (3D), from the side (2D)."""
    chosen = [snaps[0]] + ([snaps[-1]] if len(snaps) > 1 else [])
    fig, axes = plt.subplots(1, len(chosen), figsize=(4.5 * len(chosen), 3.6), squeeze=False, layout="constrained")
    side = False
    for ax, path in zip(axes[0], chosen):
        with h5py.File(path, "r") as f:
            t = float(f["Header"].attrs["time"])
            side = int(f["Header"].attrs["dimension"]) == 2
            pos = f["Particles/position"][:]
            vel = f["Particles/velocity"][:]
            kind = f["Particles/kind"][:]
        fluid = kind == 0
        if side:  # the plane x-z
            wall, a, b = ~fluid, 0, 2
        else:     # from above: the boundary above the lowest floor
            wall, a, b = ~fluid & (pos[:, 2] > np.min(pos[:, 2]) + 1e-6), 0, 1
        ax.scatter(pos[wall, a], pos[wall, b], s=0.2, c="0.65", rasterized=True)
        sc = ax.scatter(pos[fluid, a], pos[fluid, b], s=0.4, c=np.linalg.norm(vel[fluid], axis=1), cmap="viridis",
                        vmin=0, rasterized=True)
        ax.set_aspect("equal")
        ax.set_title(f"t = {t:.3f} s", fontsize=9)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("z (m)" if side else "y (m)")
        fig.colorbar(sc, ax=ax, label="speed (m/s)", shrink=0.8)
    view = "from the side" if side else "from above"
    return embed(fig, f"The case {view} at the first and the last snapshot: fluid coloured by speed, walls grey")


def run_details(run):
    items = []
    log = os.path.join(run, "run.log")
    if os.path.exists(log):
        with open(log) as f:
            lines = f.read().splitlines()
        keep = lines[:4] + [ln for ln in lines if "finished" in ln or "stopped" in ln
                            or "error" in ln or "excluded" in ln][-6:]
        items.append("<pre>" + html.escape("\n".join(keep)) + "</pre>")
    steps = os.path.join(run, "steps.csv")
    if os.path.exists(steps):
        t = Table(steps)
        if len(t.rows) > 1:
            fig, ax = plt.subplots(figsize=(8, 2.4), layout="constrained")
            ax.plot(t.numbers("time"), t.numbers("dt"), lw=0.8)
            ax.set_xlabel("time (s)")
            ax.set_ylabel("dt (s)")
            ax.grid(alpha=0.3)
            items.append(embed(fig, f"Time step over the run: {len(t.rows)} steps (steps.csv)"))
    resolved = os.path.join(run, "resolved.txt")
    if os.path.exists(resolved):
        with open(resolved) as f:
            items.append("<details><summary>Every parameter as resolved (resolved.txt)</summary><pre>"
                         + html.escape(f.read()) + "</pre></details>")
    return "\n".join(items)


def section(title, body, missing_hint, anchor=None):
    if not body:
        body = f"<p class=missing>Not computed for this run: {missing_hint}</p>"
    a = f' id="{anchor}"' if anchor else ""
    return f"<section{a}><h2>{html.escape(title)}</h2>\n{body}\n</section>"


def files(run, *patterns):
    out = []
    for p in patterns:
        out += sorted(glob.glob(os.path.join(run, p)))
    return out


def csv_table(path, limit=40):
    t = Table(path)
    rows = [[html.escape(c) for c in r] for r in t.rows[:limit]]
    out = table([html.escape(h) for h in t.header], rows)
    if len(t.rows) > limit:
        out += f"<p>({len(t.rows) - limit} more rows in {html.escape(os.path.basename(path))}.)</p>"
    return out


def experiment_html(run):
    """What `damsph lab compare` wrote into RUN/lab-compare: the fronts'
    distances and overlap per camera frame, their figures, the sectors of
    both, the depth differences (maps, per frame, at points, along lines),
    and the experiment's hazard maps (`damsph hazard --experiment ... -o
    RUN/lab-compare/hazard`)."""
    out = ""
    for p in files(run, "lab-compare/front/*comparison*.csv"):
        out += "<h3>Fronts: model against experiment per camera frame</h3>" + csv_table(p)
    out += "".join(png_html(p, os.path.basename(p)) for p in files(run, "lab-compare/front/*.png")[:4])
    out += "".join(png_html(p, os.path.basename(p)) for p in files(run, "lab-compare/sectors/*.png"))
    for p in files(run, "lab-compare/depth/difference.csv"):
        out += "<h3>Depth differences, experiment - model, per frame</h3>" + csv_table(p)
    out += "".join(png_html(p, f"{os.path.basename(p)}: experiment - model depth")
                   for p in files(run, "lab-compare/depth/depth_difference.png", "lab-compare/depth/difference_summary.png"))
    lines = files(run, "lab-compare/depth/line_*.png")
    if lines:
        out += "<h3>Depths along lines</h3>" + "".join(png_html(p, os.path.basename(p)) for p in lines)
    for p in files(run, "lab-compare/depth_points.csv"):
        out += "<h3>Depths at points</h3>" + csv_table(p)
    hazard = files(run, "lab-compare/hazard/*.png")
    if hazard or files(run, "lab-compare/hazard/points.csv"):
        out += ("<h3>Hazard of the experiment</h3><p>From the experiment's depth maps, with the front celerity "
                "(1 / |grad arrival time|) as the speed: an estimate of the flow speed near the front only "
                "(docs/theory.md, Front celerity).</p>")
        out += "".join(png_html(p, "experiment: " + os.path.basename(p)) for p in hazard)
        for p in files(run, "lab-compare/hazard/points.csv"):
            out += csv_table(p)
    return out


STYLE = """
body { font-family: sans-serif; max-width: 62em; margin: 2em auto; color: #222; }
h1 { border-bottom: 2px solid #345; } h2 { color: #345; margin-top: 1.6em; }
figure { margin: 1em 0; } img { max-width: 100%; } figcaption { font-size: 0.85em; color: #555; }
table { border-collapse: collapse; font-size: 0.8em; } td, th { border: 1px solid #ccc; padding: 2px 6px; }
th { background: #eef; } a.n { color: #124; text-decoration: none; border-bottom: 1px dotted #124; }
pre { background: #f4f4f4; padding: 0.5em; overflow-x: auto; font-size: 0.8em; }
.missing { color: #777; font-style: italic; } .note { font-size: 0.85em; color: #555; }
"""


def main(run, out_html):
    snaps = sorted(glob.glob(os.path.join(run, "snapshots", "part_*.h5")))
    title = os.path.basename(os.path.abspath(run))
    header = None
    if snaps:
        with h5py.File(snaps[0], "r") as f:
            header = dict(f["Header"].attrs)
        title = str(header["case_name"])
    html_dir = os.path.dirname(os.path.abspath(out_html))
    os.makedirs(html_dir, exist_ok=True)
    summary = Summary(run, html_dir)
    summary_body, points = summary_html(run, summary, header)
    geometry = Geometry(run)
    crop = hazard_crop(run, geometry)
    parts = [section("Summary", summary_body, "", "summary")]
    parts.append(section("The flood", flood_animation(run, geometry, crop),
                         "run <code>damsph depth RUN</code> (maps at every snapshot: one frame each)"))
    maps = hazard_maps(run, geometry, points)
    for p in files(run, "hazard/points.csv"):
        t = Table(p)
        when = t.text("time_model")[0] if t.rows else "?"
        maps += f"<h3>At one instant (t = {html.escape(when)} s, hazard/points.csv)</h3>" + csv_table(p)
    tifs = files(run, "hazard/*.tif", "depth/*.tif")
    if tifs:
        maps += "<p>GeoTIFF maps for GIS: " + ", ".join(
            f'<a href="{html.escape(os.path.relpath(t, html_dir))}">{html.escape(os.path.relpath(t, run))}</a>'
            for t in tifs) + "</p>"
    parts.append(section("Hazard maps", maps, "run <code>damsph hazard RUN</code>"))
    fronts = front_grid(run, geometry)
    for p in files(run, "front/front.csv"):
        fronts += plot_fronts(p, geometry, crop)
    for p in files(run, "front/*comparison*.csv"):
        fronts += csv_table(p)
    parts.append(section("Wave fronts", fronts, "run <code>damsph front RUN</code>"))
    parts.append(section("Discharge", plot_flows(files(run, "flow/flow_*.csv")),
                         "run <code>damsph flow RUN --boxes FILE</code>"))
    gauges = plot_gauges(files(run, "gauges/*.csv") + [p for p in files(run, "measure/*.csv")
                                                       if not p.endswith("points.csv")])
    parts.append(section("Gauges", gauges, "declare gauges in the case (&lt;special&gt;&lt;gauges&gt;) "
                                           "or run <code>damsph measure</code>"))
    sectors = "".join(png_html(p, os.path.basename(p)) for p in files(run, "sectors/*.png"))
    parts.append(section("Sectors", sectors, "run <code>damsph sectors RUN</code>"))
    case_html = ""
    if header is not None:
        case_html = (f"<p>{html.escape(title)}: {int(header['dimension'])}D, dp = {float(header['dp'])} m, "
                     f"h = {float(header['h']):.4g} m, {int(header['particle_count'])} particles; "
                     f"damsph {html.escape(str(header['code_version']))} ({html.escape(str(header['git_hash']))}); "
                     f"{len(snaps)} snapshots.</p>" + snapshot_views(snaps))
    parts.append(section("The case", case_html, "the run has no snapshot yet"))
    parts.append(section("The run", run_details(run), "no run.log / steps.csv"))
    parts.append(section("Experiment against the model", experiment_html(run),
                         "run <code>damsph lab compare RUN --fronts FRONTS.csv --depth DEPTH</code> "
                         "(its default output folder, RUN/lab-compare, is shown here)"))
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>damsph report: {html.escape(title)}</title>
<style>{STYLE}</style></head><body>
<h1>damsph report: {html.escape(title)}</h1>
<p>Run folder: <code>{html.escape(os.path.abspath(run))}</code></p>
{''.join(parts)}
</body></html>
"""
    summary_csv = os.path.splitext(out_html)[0] + "_summary.csv"
    summary.write(summary_csv)
    tmp = out_html + f".tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(page)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, out_html)
    print(out_html)
    print(summary_csv)


if __name__ == "__main__":
    if len(sys.argv) < 2 or len(sys.argv) > 3:
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    try:
        main(run_dir, sys.argv[2] if len(sys.argv) > 2 else os.path.join(run_dir, "report.html"))
    except BadInput as e:
        print(f"report.py: error: {e}", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)
