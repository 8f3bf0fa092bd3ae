#!/usr/bin/env bash
# The Turin breach at its physical 3 cm over several dp (issue 25, point 5):
# validation/cases/turin-breach.xml (mDBC flood walls, symmetric half) run to
# t = 0.5 s at each dp, `damsph flow` with validation/cases/turin-breach.boxes,
# then scripts/breach_volumes.py: the volume passed by 0.5 s at each dp beside
# the slot-weir estimate, the two finest dp within 5 %, a figure and a table.
#
#   scripts/turin-breach-convergence.sh OUT [DP ...]
#
# DP default: 0.015 0.0075 0.005 (2, 4 and 6 particles across the 3 cm; each
# divides the half-breach 0.015 m). A dp whose flow table exists is not run
# again; an interrupted run is continued from its checkpoint (--resume).
# Environment: DAMSPH (default build/release/damsph), BACKEND (cpu or cuda,
# default cpu), THREADS (default: all cores), LAUNCH (a launcher for the
# runs, e.g. "mpirun -n 64" on a cluster: docs/parallel.md), TMAX (0.5).
# Cost (particles at dp 0.015 / 0.0075 / 0.005: 0.15 M / 1.2 M / 3.9 M; steps
# about 2,600 / 5,200 / 7,800): on the 2-core VM the first takes about
# 25 min, the second some 7 hours, the third two days: the two finer are a
# GPU's or a cluster's job.
set -euo pipefail
if [ $# -lt 1 ]; then
  sed -n 2,20p "$0"
  exit 2
fi
OUT=$1
shift
DPS=("$@")
[ ${#DPS[@]} -gt 0 ] || DPS=(0.015 0.0075 0.005)
DAMSPH=${DAMSPH:-build/release/damsph}
BACKEND=${BACKEND:-cpu}
TMAX=${TMAX:-0.5}
CASE=validation/cases/turin-breach.xml
BOXES=validation/cases/turin-breach.boxes
PYTHON=${PYTHON:-python3}
LAUNCH=${LAUNCH:-}
THREAD_ARGS=()
[ -n "${THREADS:-}" ] && THREAD_ARGS=(--threads "$THREADS")
mkdir -p "$OUT"
RUNS=()
for dp in "${DPS[@]}"; do
  dir=$OUT/dp-$dp
  RUNS+=("$dir")
  if [ -f "$dir/flow/flow_reservoir.csv" ]; then
    echo "== dp $dp: done earlier ($dir)"
    continue
  fi
  start=$SECONDS
  if [ -f "$dir/run.log" ]; then
    echo "== dp $dp: continuing $dir"
    # shellcheck disable=SC2086
    $LAUNCH "$DAMSPH" run --resume "$dir" --backend "$BACKEND" "${THREAD_ARGS[@]}" -q
  else
    echo "== dp $dp: running into $dir"
    # shellcheck disable=SC2086
    $LAUNCH "$DAMSPH" run "$CASE" --dp "$dp" --tmax "$TMAX" --backend "$BACKEND" "${THREAD_ARGS[@]}" -o "$dir" -q
  fi
  "$DAMSPH" flow "$dir" --boxes "$BOXES" --overwrite > /dev/null
  echo "   dp $dp took $((SECONDS - start)) s"
done
"$PYTHON" scripts/breach_volumes.py "${RUNS[@]}" --tmax "$TMAX" \
  --png "$OUT/turin-breach-volumes.png" --csv "$OUT/turin-breach-volumes.csv"
