#!/usr/bin/env python3
"""The volume a breach has passed by time t, over several dp, beside the
orifice (slot weir) estimate; the convergence check of the Turin breach.

    breach_volumes.py RUN_DIR [RUN_DIR ...] --tmax 0.5 --tolerance 0.05 \
        --png OUT.png --csv OUT.csv

Each RUN_DIR is a `damsph run` of validation/cases/turin-breach.xml (any dp)
on which `damsph flow RUN --boxes validation/cases/turin-breach.boxes` has
written flow/flow_reservoir.csv. The volume passed is the reservoir's loss,
(N(0) - N(t)) m / rho0 from the fluid particle count of the box (mass, not
m / rho: the density's compression changes no count; m = rho0 dp^3 on
GenCase's lattice), doubled for a symmetric half (Symmetry 1: the run is
half the breach). dp, the water depth H (hswl + dp) and Symmetry come from
the run's resolved.txt, so the script needs the run's text files only
(not its snapshots).

Orifice estimate (quasi-steady; the level's fall is neglected: 3.2 L of
the half reservoir's 1.125 m2 by 0.5 s is 3 mm, 0.7 % of H at the end, which
would lower the estimate by about 0.5 %): a vertical slot of width b = 0.03 m from the floor up, opened from
the floor by a gate rising at w = 4.421 m/s, discharges through its open
height a(t) = min(w t, H) as a strip of orifice,
    Q(t) = Cd b sqrt(2 g) (2/3) (H^1.5 - (H - a)^1.5),
which is the sharp-crested slot weir Q = (2/3) Cd b sqrt(2 g) H^1.5 once
a >= H (Henderson 1966, Open Channel Flow, sec. 6.7; Chow 1959 sec. 14-8),
with Cd = 0.60-0.62 for a sharp slot with side contractions. It ignores the
start from rest (the water near the breach accelerates over a time of order
b / sqrt(2 g H) = 0.01 s, small beside 0.5 s), so it bounds the volume from
above by a few per cent.

Prints, per run: its walls (DBC, mDBC and slip mode), dp, particles across
the breach (b / dp), H, the volume passed by tmax (L, the full breach) and
its ratio to the estimate with Cd = 0.61; then, for each wall model, the
relative difference of its two finest dp, and exits 1 if one exceeds the
tolerance. With three dp or more of a wall model it also gives, from its
three finest, the observed order of convergence, the volume extrapolated to
dp -> 0 and the fine run's grid convergence index (GCI), by the procedure
of Celik, Ghia, Roache, Freitas, Coleman and Raad 2008 (J. Fluids Eng.
130:078001; Roache 1994 for the GCI): what the fine run's volume is
uncertain by from its resolution, which the two-dp difference alone does
not say when dp's ratio is small.
"""
import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_io import BadInput, Table, read_resolved  # noqa: E402

G = 9.81
BREACH_WIDTH = 0.03  # m, the laboratory's slot
GATE_SPEED = 4.421  # m/s, 0.42 m in 0.095 s


def read_counts(path):
    """(time, fluid particles in the box) rows of a damsph flow zone file."""
    if not os.path.exists(path):
        sys.exit(f"{path}: not found (damsph flow RUN --boxes validation/cases/turin-breach.boxes writes it)")
    try:
        table = Table(path)
        return list(zip(table.numbers("time"), (int(n) for n in table.numbers("particles"))))
    except BadInput as e:
        sys.exit(str(e))


def run_geometry(run):
    """dp, a fluid particle's rest volume m / rho0, the water depth H and
    whether the run is a symmetric half, from the run's resolved.txt."""
    path = os.path.join(run, "resolved.txt")
    if not os.path.exists(path):
        sys.exit(f"{path}: not found (written by damsph run into its output directory)")
    values = read_resolved(path)
    try:
        if int(values["dimension"]) != 3:
            sys.exit(f"{path}: a 2D run; the breach volumes are of a 3D case")
        dp = float(values["dp"])
        hswl = float(values["hswl"])
        half = values.get("Symmetry", "0").split()[0] == "1"
        walls = "mDBC" if values.get("Boundary", "1").split()[0] == "2" else "DBC"
    except (KeyError, ValueError) as e:
        sys.exit(f"{path}: cannot read dimension, dp, hswl or Symmetry ({e})")
    if walls == "mDBC":
        walls += " slip " + values.get("SlipMode", "1").split()[0]
    # GenCase's hswl is the fluid's top particle minus its lowest; on this
    # case's lattice those sit dp/2 inside the water's surface and the floor's.
    return dp, dp**3, hswl + dp, half, walls


def orifice_volume(depth, cd, t):
    """Volume (m3) the slot passes from t = 0 to t by the quasi-steady
    estimate: the integral of Q(t) above in closed form, with
    K = (2/3) Cd b sqrt(2 g) and the gate's opening time t_H = H / w:
    K (H^1.5 t + ((H - w t)^2.5 - H^2.5) / (2.5 w)) while it opens, and
    K H^1.5 (t - 0.4 t_H) after."""
    k = cd * BREACH_WIDTH * math.sqrt(2 * G) * 2.0 / 3.0
    w = GATE_SPEED
    if w * t < depth:
        return k * (depth**1.5 * t + ((depth - w * t) ** 2.5 - depth**2.5) / (2.5 * w))
    return k * depth**1.5 * (t - 0.4 * depth / w)


def volume_at(curve, t, run):
    """The volume at time t, linear between the snapshots around it (a
    snapshot falls at the first step at or after its output time, a fraction
    of a step late)."""
    for (t0, v0), (t1, v1) in zip(curve, curve[1:]):
        if t0 <= t <= t1:
            return v0 + (v1 - v0) * (t - t0) / (t1 - t0) if t1 > t0 else v1
    last = curve[-1][0]
    if abs(last - t) <= 1e-9:
        return curve[-1][1]
    sys.exit(f"{run}: the snapshots end at t = {last} s, before {t} s (an unfinished run: --resume it)")


def grid_convergence(fine, medium, coarse):
    """Celik et al. (2008) from three (dp, volume) pairs, finest first:
    (order p, extrapolated volume, GCI of the fine run as a fraction, s),
    s = +1 for monotone convergence, -1 for oscillatory; None when the three
    volumes give no order (two equal, or the iteration for p diverges). For
    the ratios r21 = dp2 / dp1, r32 = dp3 / dp2, e21 = V2 - V1, e32 = V3 - V2,
    s = sign(e32 / e21), p solves
        p = |ln|e32 / e21| + ln((r21^p - s) / (r32^p - s))| / ln r21
    (by fixed-point iteration, the paper's eq. 3), and
        V_ext = (r21^p V1 - V2) / (r21^p - 1),
        GCI_fine = 1.25 |(V1 - V2) / V1| / (r21^p - 1)."""
    (h1, v1), (h2, v2), (h3, v3) = fine, medium, coarse
    r21, r32 = h2 / h1, h3 / h2
    e21, e32 = v2 - v1, v3 - v2
    if e21 == 0 or e32 == 0 or r21 <= 1 or r32 <= 1:
        return None
    s = 1.0 if e32 / e21 > 0 else -1.0
    p = abs(math.log(abs(e32 / e21))) / math.log(r21)
    for _ in range(200):
        q = (r21**p - s) / (r32**p - s)
        if q <= 0:
            return None
        p_new = abs(math.log(abs(e32 / e21)) + math.log(q)) / math.log(r21)
        if abs(p_new - p) <= 1e-12 * max(1.0, p):
            p = p_new
            break
        p = p_new
    else:
        return None
    if p <= 0 or not math.isfinite(p):
        return None
    rp = r21**p
    return p, (rp * v1 - v2) / (rp - 1), 1.25 * abs((v1 - v2) / v1) / (rp - 1), s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="damsph run directories (with flow/flow_reservoir.csv)")
    ap.add_argument("--tmax", type=float, default=0.5, help="the time the volumes are compared at (s)")
    ap.add_argument("--tolerance", type=float, default=0.05, help="the two finest dp's largest relative difference")
    ap.add_argument("--zone", default="reservoir", help="the flow box whose loss is the breach's volume")
    ap.add_argument("--png", help="figure: the volume passed against time, each dp and the estimate")
    ap.add_argument("--csv", help="table of the volumes")
    args = ap.parse_args()

    results = []
    for run in args.runs:
        counts = read_counts(os.path.join(run, "flow", f"flow_{args.zone}.csv"))
        dp, volume, depth, half, walls = run_geometry(run)
        factor = 2.0 if half else 1.0
        n0 = counts[0][1]
        curve = [(t, (n0 - n) * volume * factor) for t, n in counts]
        results.append(dict(run=run, dp=dp, depth=depth, walls=walls, volume=volume_at(curve, args.tmax, run),
                            curve=curve))
    results.sort(key=lambda r: (r["walls"], -r["dp"]))

    print(f"breach volume by t = {args.tmax} s (full breach, L); estimate: quasi-steady slot, Cd 0.61")
    print(f"{'walls':>12} {'dp (m)':>8} {'across':>6} {'H (m)':>7} {'V (L)':>8} {'estimate (L)':>12} {'V/estimate':>10}  run")
    for r in results:
        r["estimate"] = orifice_volume(r["depth"], 0.61, args.tmax)
        print(f"{r['walls']:>12} {r['dp']:8.4f} {BREACH_WIDTH / r['dp']:6.1f} {r['depth']:7.4f} {r['volume'] * 1e3:8.3f} "
              f"{r['estimate'] * 1e3:12.3f} {r['volume'] / r['estimate']:10.3f}  {r['run']}")
    status = 0
    # The convergence of each wall model's runs: its two finest dp.
    for walls in sorted({r["walls"] for r in results}):
        series = [r for r in results if r["walls"] == walls]
        if len(series) >= 2:
            a, b = series[-2], series[-1]
            diff = (b["volume"] - a["volume"]) / b["volume"]
            verdict = "holds" if abs(diff) <= args.tolerance else "FAILS"
            print(f"{walls}: the two finest dp ({a['dp']}, {b['dp']}): {diff * 100:+.2f} % "
                  f"(bound {args.tolerance * 100:.0f} %): {verdict}")
            if abs(diff) > args.tolerance:
                status = 1
        if len(series) < 3:
            print(f"{walls}: {len(series)} dp; the convergence study needs at least three")
        else:
            c, m, f = series[-3:]
            gci = grid_convergence((f["dp"], f["volume"]), (m["dp"], m["volume"]), (c["dp"], c["volume"]))
            if gci is None:
                print(f"{walls}: dp {c['dp']}, {m['dp']}, {f['dp']}: no order of convergence "
                      "(two volumes equal, or none fits the three)")
            else:
                p, v_ext, index, sign = gci
                kind = "monotone" if sign > 0 else "oscillatory"
                print(f"{walls}: dp {c['dp']}, {m['dp']}, {f['dp']}: {kind} convergence, observed order {p:.3f}, "
                      f"extrapolated to dp -> 0 {v_ext * 1e3:.3f} L ({v_ext / f['estimate']:.3f} x the estimate), "
                      f"GCI of dp {f['dp']} {index * 100:.1f} % (Celik et al. 2008)")

    if args.csv:
        tmp = args.csv + ".tmp"
        with open(tmp, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["walls", "dp [m]", "particles across", "H [m]", f"volume by {args.tmax} s [L]",
                        "estimate Cd 0.61 [L]", "run"])
            for r in results:
                w.writerow([r["walls"], r["dp"], BREACH_WIDTH / r["dp"], r["depth"], r["volume"] * 1e3,
                            r["estimate"] * 1e3, r["run"]])
        os.replace(tmp, args.csv)
    if args.png:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        for r in results:
            t = [p[0] for p in r["curve"]]
            v = [p[1] * 1e3 for p in r["curve"]]
            ax.plot(t, v, marker="o", ms=3,
                    label=f"{r['walls']}, dp {r['dp'] * 1e3:g} mm ({BREACH_WIDTH / r['dp']:.0f} across)")
        h = results[-1]["depth"]
        ts = [args.tmax * i / 50 for i in range(51)]
        for cd, style in ((0.60, ":"), (0.62, "--")):
            ax.plot(ts, [orifice_volume(h, cd, t) * 1e3 for t in ts], "k" + style, lw=1,
                    label=f"slot estimate, Cd {cd:.2f}, H {h:.4f} m")
        ax.set_xlabel("t (s)")
        ax.set_ylabel("volume through the breach (L)")
        ax.set_title("Turin breach at its physical 3 cm")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        tmp = args.png + ".tmp.png"
        fig.savefig(tmp, dpi=120)
        os.replace(tmp, args.png)
    return status


if __name__ == "__main__":
    sys.exit(main())
