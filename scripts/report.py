#!/usr/bin/python3
"""One self-contained HTML page for a damsph run: the case, the run summary,
gauge plots, discharge, wave fronts, sectors and the depth/hazard maps that the
analyses of `damsph` wrote into the run folder. Pictures are embedded (base64),
so the page can be mailed or archived alone.

Usage: scripts/report.py RUN_DIR [OUT.html]      (default RUN_DIR/report.html)

It only presents what exists: a section whose files are absent says which
command makes them. CSV files are damsph's: '#' comment lines, a header whose
names carry units in brackets ("time [s]").
"""
import base64
import csv
import glob
import html
import io
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_csv(path):
    """(header, rows) of a damsph CSV; rows as lists of strings."""
    with open(path, newline="") as f:
        lines = [ln for ln in f if not ln.startswith("#") and ln.strip()]
    reader = csv.reader(lines)
    header = next(reader, [])
    return header, [r for r in reader]


def numeric_columns(header, rows):
    """{name: float array} of the columns that parse as numbers."""
    cols = {}
    for k, name in enumerate(header):
        try:
            cols[name] = np.array([float(r[k]) if r[k] != "" else np.nan for r in rows])
        except (ValueError, IndexError):
            pass
    return cols


def figure_html(fig, caption):
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100, bbox_inches="tight")
    plt.close(fig)
    data = base64.b64encode(buf.getvalue()).decode("ascii")
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(caption)}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def png_html(path, caption):
    with open(path, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(caption)}">'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def table_html(header, rows, limit=60):
    out = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header) + "</tr>"]
    for r in rows[:limit]:
        out.append("<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>")
    out.append("</table>")
    if len(rows) > limit:
        out.append(f"<p>({len(rows) - limit} more rows in the CSV.)</p>")
    return "\n".join(out)


def plot_series(path, title, ylabel_filter=None):
    """Every numeric column against the first one (time)."""
    header, rows = read_csv(path)
    cols = numeric_columns(header, rows)
    if len(header) < 2 or header[0] not in cols or len(rows) == 0:
        return f"<p>{html.escape(path)}: nothing to plot.</p>"
    t = cols[header[0]]
    fig, ax = plt.subplots(figsize=(8, 3.6))
    shown = 0
    for name in header[1:]:
        if name not in cols or (ylabel_filter and ylabel_filter not in name):
            continue
        ax.plot(t, cols[name], label=name, lw=1.2)
        shown += 1
    if shown == 0:
        plt.close(fig)
        return f"<p>{html.escape(path)}: no column to plot.</p>"
    ax.set_xlabel(header[0])
    ax.grid(alpha=0.3)
    if shown <= 12:
        ax.legend(fontsize=7, ncol=2)
    ax.set_title(title)
    return figure_html(fig, f"{title} ({os.path.basename(path)})")


def plot_gauges(paths):
    """The in-run gauges: water levels (swl, maxz) on one plot, velocities each."""
    levels, others = [], ""
    for p in paths:
        header, rows = read_csv(p)
        cols = numeric_columns(header, rows)
        name = os.path.splitext(os.path.basename(p))[0]
        level = next((h for h in header if h.startswith("swl_z") or h.startswith("zmax")), None)
        if level and header[0] in cols and level in cols:
            levels.append((name, cols[header[0]], cols[level]))
        else:
            others += plot_series(p, f"Gauge {name}")
    out = ""
    if levels:
        fig, ax = plt.subplots(figsize=(8, 4))
        for name, t, z in levels:
            ax.plot(t, z, lw=1.2, label=name)
        ax.set_xlabel("time (s)")
        ax.set_ylabel("water level (m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=4)
        out = figure_html(fig, f"Water level at the {len(levels)} level gauges (gauges/*.csv)")
    return out + others


def snapshot_view(path):
    with h5py.File(path, "r") as f:
        t = float(f["Header"].attrs["time"])
        pos = f["Particles/position"][:]
        vel = f["Particles/velocity"][:]
        kind = f["Particles/kind"][:]
    fluid = kind == 0
    speed = np.linalg.norm(vel[fluid], axis=1)
    fig, ax = plt.subplots(figsize=(8, 5))
    wall = ~fluid & (pos[:, 2] > np.min(pos[:, 2]) + 1e-6)
    ax.scatter(pos[wall, 0], pos[wall, 1], s=0.2, c="0.65")
    sc = ax.scatter(pos[fluid, 0], pos[fluid, 1], s=0.6, c=speed, cmap="viridis", vmin=0)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.colorbar(sc, ax=ax, label="speed (m/s)")
    return figure_html(fig, f"Top view at t = {t:.3f} s: fluid coloured by speed, walls grey")


def plot_fronts(path):
    header, rows = read_csv(path)
    cols = numeric_columns(header, rows)
    names = {h.split(" ")[0]: h for h in header}
    need = ["instant", "polyline", "x", "y"]
    if not all(n in names and names[n] in cols for n in need):
        return table_html(header, rows, 20)
    inst, line = cols[names["instant"]], cols[names["polyline"]]
    x, y = cols[names["x"]], cols[names["y"]]
    instants = np.unique(inst)
    chosen = instants[np.linspace(0, len(instants) - 1, min(8, len(instants))).astype(int)]
    fig, ax = plt.subplots(figsize=(8, 5))
    cmap = plt.get_cmap("plasma")
    for k, n in enumerate(chosen):
        sel = inst == n
        for pl in np.unique(line[sel]):
            s = sel & (line == pl)
            ax.plot(x[s], y[s], color=cmap(k / max(1, len(chosen) - 1)), lw=1,
                    label=f"instant {int(n)}" if pl == np.unique(line[sel])[0] else None)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(fontsize=7)
    return figure_html(fig, f"Wave fronts ({os.path.basename(path)})")


def run_summary(run):
    items = []
    log = os.path.join(run, "run.log")
    if os.path.exists(log):
        with open(log) as f:
            lines = f.read().splitlines()
        keep = [ln for ln in lines[:4]] + [ln for ln in lines if "finished" in ln or "stopped" in ln
                                            or "error" in ln or "excluded" in ln][-6:]
        items.append("<pre>" + html.escape("\n".join(keep)) + "</pre>")
    steps = os.path.join(run, "steps.csv")
    if os.path.exists(steps):
        header, rows = read_csv(steps)
        cols = numeric_columns(header, rows)
        if len(rows) > 1 and "time [s]" in cols and "dt [s]" in cols:
            fig, ax = plt.subplots(figsize=(8, 3))
            ax.plot(cols["time [s]"], cols["dt [s]"], lw=1)
            ax.set_xlabel("time (s)")
            ax.set_ylabel("dt (s)")
            ax.grid(alpha=0.3)
            items.append(figure_html(fig, f"Time step over the run: {len(rows)} steps"))
    resolved = os.path.join(run, "resolved.txt")
    if os.path.exists(resolved):
        with open(resolved) as f:
            items.append("<details><summary>Every parameter as resolved (resolved.txt)</summary><pre>"
                         + html.escape(f.read()) + "</pre></details>")
    return "\n".join(items)


def section(title, body, missing_hint):
    if not body:
        body = f"<p class=missing>Not computed for this run: {missing_hint}</p>"
    return f"<section><h2>{html.escape(title)}</h2>\n{body}\n</section>"


def files(run, *patterns):
    out = []
    for p in patterns:
        out += sorted(glob.glob(os.path.join(run, p)))
    return out


def experiment_html(run):
    """What `damsph lab compare` wrote into RUN/lab-compare: the fronts'
    distances and overlap per camera frame, their figures, the sectors of
    both, the depth differences (maps, per frame, at points, along lines),
    and the experiment's hazard maps (`damsph hazard --experiment ... -o
    RUN/lab-compare/hazard`)."""
    out = ""
    for p in files(run, "lab-compare/front/*comparison*.csv"):
        header, rows = read_csv(p)
        out += "<h3>Fronts: model against experiment per camera frame</h3>" + table_html(header, rows, 40)
    out += "".join(png_html(p, os.path.basename(p)) for p in files(run, "lab-compare/front/*.png")[:6])
    out += "".join(png_html(p, os.path.basename(p)) for p in files(run, "lab-compare/sectors/*.png"))
    for p in files(run, "lab-compare/depth/difference.csv"):
        header, rows = read_csv(p)
        out += "<h3>Depth differences, experiment - model, per frame</h3>" + table_html(header, rows, 40)
    out += "".join(png_html(p, f"{os.path.basename(p)}: experiment - model depth")
                   for p in files(run, "lab-compare/depth/depth_difference.png", "lab-compare/depth/difference_summary.png"))
    lines = files(run, "lab-compare/depth/line_*.png")
    if lines:
        out += "<h3>Depths along lines</h3>" + "".join(png_html(p, os.path.basename(p)) for p in lines)
    for p in files(run, "lab-compare/depth_points.csv"):
        header, rows = read_csv(p)
        out += "<h3>Depths at points</h3>" + table_html(header, rows, 40)
    hazard = files(run, "lab-compare/hazard/*.png")
    if hazard or files(run, "lab-compare/hazard/points.csv"):
        out += ("<h3>Hazard of the experiment</h3><p>From the experiment's depth maps, with the front celerity "
                "(1 / |grad arrival time|) as the speed: an estimate of the flow speed near the front only "
                "(docs/theory.md, Front celerity).</p>")
        out += "".join(png_html(p, "experiment: " + os.path.basename(p)) for p in hazard)
        for p in files(run, "lab-compare/hazard/points.csv"):
            header, rows = read_csv(p)
            out += table_html(header, rows)
    return out


def main(run, out_html):
    snaps = sorted(glob.glob(os.path.join(run, "snapshots", "part_*.h5")))
    title = os.path.basename(os.path.abspath(run))
    case_html = ""
    if snaps:
        with h5py.File(snaps[0], "r") as f:
            h = f["Header"].attrs
            title = str(h["case_name"])
            case_html = (f"<p>{html.escape(title)}: {int(h['dimension'])}D, dp = {float(h['dp'])} m, "
                         f"h = {float(h['h']):.4g} m, {int(h['particle_count'])} particles; "
                         f"damsph {html.escape(str(h['code_version']))} ({html.escape(str(h['git_hash']))}); "
                         f"{len(snaps)} snapshots.</p>")
        case_html += snapshot_view(snaps[0])
        if len(snaps) > 1:
            case_html += snapshot_view(snaps[-1])
    parts = [section("The case", case_html, "the run has no snapshot yet"),
             section("The run", run_summary(run), "no run.log / steps.csv")]
    gauges = plot_gauges(files(run, "gauges/*.csv"))
    gauges += "".join(plot_series(p, f"Measured: {os.path.splitext(os.path.basename(p))[0]}")
                      for p in files(run, "measure/*.csv") if not p.endswith("points.csv"))
    parts.append(section("Gauges", gauges, "declare gauges in the case (&lt;special&gt;&lt;gauges&gt;) "
                                           "or run <code>damsph measure</code>"))
    flows = "".join(plot_series(p, f"Flow, box {os.path.basename(p)[5:-4]}", "m3") for p in files(run, "flow/flow_*.csv"))
    parts.append(section("Discharge", flows, "run <code>damsph flow RUN --boxes FILE</code>"))
    fronts = "".join(plot_fronts(p) for p in files(run, "front/front.csv"))
    fronts += "".join(png_html(p, os.path.basename(p)) for p in files(run, "front/*.png")[:6])
    comparison = files(run, "front/*comparison*.csv")
    for p in comparison:
        header, rows = read_csv(p)
        fronts += table_html(header, rows, 40)
    parts.append(section("Wave fronts", fronts, "run <code>damsph front RUN</code>"))
    sectors = "".join(png_html(p, os.path.basename(p)) for p in files(run, "sectors/*.png"))
    if not sectors:
        sectors = "".join(plot_series(p, "Sectors") for p in files(run, "sectors/*.csv"))
    parts.append(section("Sectors", sectors, "run <code>damsph sectors RUN</code>"))
    maps = "".join(png_html(p, os.path.basename(p)) for p in files(run, "depth/*.png", "hazard/*.png"))
    for p in files(run, "hazard/points.csv"):
        header, rows = read_csv(p)
        maps += f"<h3>{html.escape(os.path.basename(p))}</h3>" + table_html(header, rows)
    tifs = files(run, "hazard/*.tif", "depth/*.tif")
    if tifs:
        maps += "<p>GeoTIFF maps for GIS: " + ", ".join(html.escape(os.path.relpath(t, run)) for t in tifs) + "</p>"
    parts.append(section("Depth and hazard maps", maps, "run <code>damsph depth RUN</code> and "
                                                        "<code>damsph hazard RUN</code>"))
    parts.append(section("Experiment against the model", experiment_html(run),
                         "run <code>damsph lab compare RUN --fronts FRONTS.csv --depth DEPTH</code> "
                         "(its default output folder, RUN/lab-compare, is shown here)"))
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>damsph report: {html.escape(title)}</title>
<style>
body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; color: #222; }}
h1 {{ border-bottom: 2px solid #345; }} h2 {{ color: #345; margin-top: 2em; }}
figure {{ margin: 1em 0; }} img {{ max-width: 100%; }} figcaption {{ font-size: 0.85em; color: #555; }}
table {{ border-collapse: collapse; font-size: 0.8em; }} td, th {{ border: 1px solid #ccc; padding: 2px 6px; }}
pre {{ background: #f4f4f4; padding: 0.5em; overflow-x: auto; font-size: 0.8em; }}
.missing {{ color: #777; font-style: italic; }}
</style></head><body>
<h1>damsph report: {html.escape(title)}</h1>
<p>Run folder: <code>{html.escape(os.path.abspath(run))}</code></p>
{''.join(parts)}
</body></html>
"""
    tmp = out_html + f".tmp.{os.getpid()}"
    with open(tmp, "w") as f:
        f.write(page)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, out_html)
    print(out_html)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run_dir = sys.argv[1]
    main(run_dir, sys.argv[2] if len(sys.argv) > 2 else os.path.join(run_dir, "report.html"))
