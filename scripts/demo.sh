#!/usr/bin/env bash
# `make demo`: the built-in default case, the thesis' flat-bottom Turin dam
# break (cases/turin-flat-coarse.xml), at a coarse resolution that finishes in
# a few minutes on two cores, then the whole post-processing chain and the
# report. Override with DEMO_DP, DEMO_TMAX, DEMO_OUT.
set -euo pipefail
damsph=${1:-build/release/damsph}
out=${DEMO_OUT:-demo-out}
dp=${DEMO_DP:-0.03}
tmax=${DEMO_TMAX:-0.5}
echo "damsph demo: cases/turin-flat-coarse.xml at dp = $dp m up to t = $tmax s -> $out/"
"$damsph" run cases/turin-flat-coarse.xml -o "$out" --dp "$dp" --tmax "$tmax" --overwrite
"$damsph" info "$out"

echo "damsph demo: post-processing"
plain="0,-1.2,2.0,1.2,$dp"   # the part of the plain the wave can reach by tmax
"$damsph" flow "$out" --boxes cases/turin-flat.boxes --overwrite
# depth: every snapshot mapped (the report animates them, one frame each)
"$damsph" depth "$out" --grid "$plain" --overwrite
# hazard: the report's points of interest are these --point (the thesis' points on the breach axis)
"$damsph" hazard "$out" --grid "$plain" --scale 30 --time "$tmax" --point 0.3,0 --point 0.5,0 --overwrite
"$damsph" front "$out" -o "$out/front" --fps 41.388 --region 0.016 -1.2 2.0 1.2 --overwrite
"$damsph" sectors "$out/front/front.csv" -o "$out/sectors" --impact 0.016 0 --overwrite
"$damsph" isosurface "$out" --from "$tmax" -q
"$damsph" vtk "$out" --tmin "$tmax"
"$damsph" report "$out"
cat <<TXT

Outputs are in $out/:
  report.html          the run and its analyses on one page (open it in a browser): the summary
                       first, its numbers linking to the CSV files below (report_summary.csv: the same, for scripts)
  snapshots/part_*.h5  one HDF5 file per output time (self-describing: h5dump -H or h5py)
  snapshots.xdmf       open in ParaView (Xdmf3 reader; use the "Point Gaussian" representation)
  gauges/*.csv         the 12 reservoir water-level gauges of the thesis (in-run)
  flow/                discharge through the breach and onto the plain (damsph flow)
  depth/, hazard/      depth and velocity maps at every snapshot, hazard classes, GeoTIFF, the
                       points of interest (hazard/points_envelope.csv), areas per class (hazard/areas.csv)
  front/, sectors/     wave fronts per camera frame and the 15-degree sectors
  isosurface/, vtk/    free surface and particles for ParaView
  steps.csv, excluded.csv, run.log, resolved.txt, case.xml, checkpoint.h5
    (continue with: damsph run --resume $out --tmax T)
Report: $out/report.html
TXT
