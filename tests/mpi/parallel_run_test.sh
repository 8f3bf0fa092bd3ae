#!/usr/bin/env bash
# `mpirun -np N damsph run` against one rank (ctest Mpi.Run.*): the same
# snapshots, steps, gauges and exclusions to the bit for N = 2, 3, 4, with
# the outputs written by every rank together or gathered to rank 0; a rank
# killed mid-run ends the whole run without a hang, and the run resumes from
# its checkpoint with another N to the same final state; only rank 0 reads
# the case.
#
# Usage: parallel_run_test.sh DAMSPH MPIEXEC CASE DP TMAX WORKDIR [KEY=VALUE ...]
# The KEY=VALUE pairs set execution parameters of the case (replacing the
# case's own), e.g. Boundary=2 SlipMode=2 Shifting=3.
set -euo pipefail
damsph=$1 mpiexec=$2 case=$3 dp=$4 tmax=$5 work=$6
shift 6
rm -rf "$work" && mkdir -p "$work"
if [ $# -gt 0 ]; then
  # The case with those parameters.
  /usr/bin/python3 - "$case" "$work/case.xml" "$@" <<'PY'
import re, sys
src, out, pairs = sys.argv[1], sys.argv[2], sys.argv[3:]
xml = open(src).read()
for pair in pairs:
    key, value = pair.split("=", 1)
    element = f'<parameter key="{key}" value="{value}" />'
    own = re.compile(r'<parameter\s+key="' + re.escape(key) + r'"[^>]*/>')
    xml, n = own.subn(element, xml)
    if n == 0:
        xml = xml.replace("<parameters>", "<parameters>" + element, 1)
open(out, "w").write(xml)
PY
  case="$work/case.xml"
fi
# How the runs write their outputs: collective (every rank its part; ctest
# sets it where the build has parallel HDF5), gather or auto. The resume
# after a kill runs with auto (gathered outputs for these small cases), so
# a checkpoint written one way is resumed the other.
output_mode=${DAMSPH_TEST_PARALLEL_OUTPUT:-auto}
run() {  # ranks, output folder, extra arguments
  local n=$1 out=$2
  shift 2
  "$mpiexec" -np "$n" --oversubscribe "$damsph" run "$@" -o "$out" --dp "$dp" -q > "$out.log" 2>&1 ||
    { echo "FAIL: mpirun -np $n damsph run exited $?"; cat "$out.log"; exit 1; }
}
compare() {  # reference folder, other folder, what
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import csv, glob, os, sys
import h5py, numpy as np
ref, other, what = sys.argv[1:4]
def rows(path):
    with open(path) as f:
        return [r for r in csv.reader(l for l in f if not l.startswith("#"))]
bad = []
snaps = sorted(glob.glob(os.path.join(ref, "snapshots", "part_*.h5")))
if not snaps:
    bad.append("no snapshots in " + ref)
for s in snaps:
    o = os.path.join(other, "snapshots", os.path.basename(s))
    if not os.path.exists(o):
        bad.append("missing " + o)
        continue
    a, b = h5py.File(s, "r")["Particles"], h5py.File(o, "r")["Particles"]
    ia, ib = np.argsort(a["id"][:]), np.argsort(b["id"][:])
    for field in a.keys():
        if not np.array_equal(a[field][:][ia], b[field][:][ib]):
            bad.append(f"{os.path.basename(s)}: {field} differs")
# The step log without its wall-clock column; gauges and exclusions whole.
ra, rb = rows(os.path.join(ref, "steps.csv")), rows(os.path.join(other, "steps.csv"))
if [r[:5] for r in ra] != [r[:5] for r in rb]:
    bad.append("steps.csv differs")
for f in ["excluded.csv"] + [os.path.join("gauges", os.path.basename(g)) for g in glob.glob(os.path.join(ref, "gauges", "*.csv"))]:
    if rows(os.path.join(ref, f)) != rows(os.path.join(other, f)):
        bad.append(f + " differs")
print(f"{what}: {len(snaps)} snapshots, {len(ra) - 1} steps compared" + ("" if not bad else ": " + "; ".join(bad[:8])))
sys.exit(1 if bad else 0)
PY
}

run 1 "$work/ranks1" "$case" --tmax "$tmax"
for n in 2 3 4; do
  run "$n" "$work/ranks$n" "$case" --tmax "$tmax" --parallel-output "$output_mode"
  compare "$work/ranks1" "$work/ranks$n" "$n ranks against 1"
  grep -q "parallel run: $n ranks" "$work/ranks$n/run.log" || { echo "FAIL: no parallel line in run.log"; exit 1; }
  if [ "$output_mode" = collective ]; then
    grep -q "every rank writes its particles into each snapshot and checkpoint" "$work/ranks$n/run.log" ||
      { echo "FAIL: run.log does not say every rank wrote the outputs"; exit 1; }
  fi
done

# The outputs gathered to rank 0 and written there instead of by every
# rank together (DAMSPH_TEST_GATHER_TOO=1): the same files.
if [ "${DAMSPH_TEST_GATHER_TOO:-0}" = 1 ]; then
  run 2 "$work/gathered" "$case" --tmax "$tmax" --parallel-output gather
  compare "$work/ranks1" "$work/gathered" "2 ranks, outputs gathered to rank 0"
  grep -q "rank 0 gathers the particles and writes the outputs" "$work/gathered/run.log" ||
    { echo "FAIL: run.log does not say the outputs were gathered"; exit 1; }
fi

# The case is read once, on rank 0: ranks 1 and 2 are given a file that is
# no case at all (an MPMD launch) and the run is still 1 rank's.
out="$work/read-once"
echo "not a case" > "$work/not-a-case.xml"
timeout 120 "$mpiexec" --oversubscribe -np 1 "$damsph" run "$case" -o "$out" --dp "$dp" --tmax "$tmax" -q : \
  -np 2 "$damsph" run "$work/not-a-case.xml" -o "$out" --dp "$dp" --tmax "$tmax" -q > "$out.log" 2>&1 ||
  { echo "FAIL: the other ranks needed the case file"; cat "$out.log"; exit 1; }
compare "$work/ranks1" "$out" "3 ranks, the case read by rank 0 alone"

# A rank killed after the first snapshot: the run ends (no hang), the
# checkpoint stays, and the run resumes on 3 ranks to 1 rank's final state.
out="$work/killed"
"$mpiexec" -np 2 --oversubscribe "$damsph" run "$case" -o "$out" --dp "$dp" --tmax "$tmax" -q \
  --parallel-output "$output_mode" > "$out.log" 2>&1 &
launcher=$!
for _ in $(seq 1 600); do
  [ -f "$out/snapshots/part_0001.h5" ] && break
  sleep 0.1
done
victim=$(pgrep -f "^$damsph run $case -o $out" | tail -1 || true)
[ -n "$victim" ] || { echo "FAIL: no rank to kill (the run ended before its second snapshot?)"; cat "$out.log"; exit 1; }
kill -9 "$victim"
ended=0
for _ in $(seq 1 600); do
  if ! kill -0 "$launcher" 2>/dev/null; then ended=1; break; fi
  sleep 0.1
done
[ "$ended" = 1 ] || { echo "FAIL: mpirun still running 60 s after a rank was killed"; kill -9 "$launcher"; exit 1; }
if wait "$launcher"; then echo "FAIL: mpirun exited 0 after a rank was killed"; exit 1; fi
echo "killed rank $victim: mpirun ended with an error, as it must"
"$mpiexec" -np 3 --oversubscribe "$damsph" run --resume "$out" -q > "$out.resume.log" 2>&1 ||
  { echo "FAIL: resume on 3 ranks"; cat "$out.resume.log"; exit 1; }
/usr/bin/python3 - "$work/ranks1" "$out" <<'PY'
import glob, os, sys
import h5py, numpy as np
ref, other = sys.argv[1:3]
last = sorted(glob.glob(os.path.join(ref, "snapshots", "part_*.h5")))[-1]
a = h5py.File(last, "r")["Particles"]
b = h5py.File(os.path.join(other, "snapshots", os.path.basename(last)), "r")["Particles"]
ia, ib = np.argsort(a["id"][:]), np.argsort(b["id"][:])
bad = [f for f in a.keys() if not np.array_equal(a[f][:][ia], b[f][:][ib])]
print("resumed on 3 ranks: final snapshot", os.path.basename(last), "equal to 1 rank's" if not bad else "differs: " + ", ".join(bad))
sys.exit(1 if bad else 0)
PY
# What parallel runs do not take yet (the CUDA backend) is refused on every
# rank, at once and with the reason, not left to hang. Without a usable GPU
# the backend is refused before that, for its own reason: either will do.
if timeout 60 "$mpiexec" -np 2 --oversubscribe "$damsph" run "$case" -o "$work/cuda" --dp "$dp" --backend cuda -q \
    > "$work/cuda.log" 2>&1; then
  echo "FAIL: a cuda run ran under mpirun"; exit 1
fi
grep -Eq "do not take the cuda backend|backend 'cuda'" "$work/cuda.log" ||
  { echo "FAIL: no reason given"; cat "$work/cuda.log"; exit 1; }
[ ! -e "$work/cuda" ] || { echo "FAIL: the refused run left a folder"; exit 1; }
echo "the cuda backend under mpirun: refused with the reason ($(grep -Eo "do not take the cuda backend|backend 'cuda': [^(;]*[^(; ]" "$work/cuda.log" | head -1))"
echo "PASS"
