#!/usr/bin/env bash
# The CUDA backend's checks on a machine with an NVIDIA GPU (written for one
# H100; a few minutes in all). From the repository root:
#   scripts/gpu-check.sh [BUILD_DIR]        (default build/gpu)
# 1. configures and builds damsph and its tests with the CUDA backend
#    (sm_90 + PTX), failing if CMake does not find nvcc;
# 2. runs the backend parity tests: the cuda stamp must PASS (not SKIP);
# 3. runs the 2D dam break through the program on the GPU (snapshots are
#    written on a host thread while the GPU steps) and checks its outputs;
#    then the Turin breach at dp 0.015 with the flood walls (mDBC slip mode
#    1, ViscoBoundFactor 0, bed friction) and compares its volume by 0.5 s
#    with the CPU's;
# 4. benchmarks the SPHERIC Test 2 dam break (cases/spheric-dambreak-3d.xml:
#    Verlet, Wendland, h = 2 dp, Molteni 0.1, alpha 0.02, DBC, CFL 0.2) at
#    dp 0.02 (114,223 particles) and dp 0.0053 (5,012,923), 100 timed steps
#    each: ms per step, particle-steps/s and GPU bytes per particle
#    (cudaMemGetInfo). Targets (issue 6): <= 6 ms/step, <= 100 B/particle.
#    Then dp 0.0053 with double pair terms (--precision double), 50 steps;
# 5. last (its slowdown is the least predictable): a short 2D run and the
#    3D parity case under compute-sanitizer's memcheck.
# The checks share one time budget, GPU_CHECK_BUDGET_S seconds from the
# start (default 540: a device call's limit is 600): each one's timeout is
# its own cap or what is left of the budget, whichever is smaller, and a
# check that would start with under 20 s left is reported as not run. So
# one call brings back the parity and the figures even if a later check
# hangs.
# Everything it prints goes to $GPU_CHECK_LOG (default gpu-check.log) as well.
# SKIP_BUILD=1 reuses an earlier build in BUILD_DIR (a rerun after a fix to
# this script only). On one H100: build 3-5 min, checks 3-4 min.
# GPU_BUNDLE=DIR: no build; the programs of DIR/bundle.tar.xz (made on a
# Debian 12 machine by scripts/gpu-bundle.sh, with every library they load)
# are unpacked and checked instead: for a GPU machine without damsph's
# Debian packages and without a network (the device machines lent to this
# project, as their tool describes their image). The tree must be the one
# the bundle was made from (its cases; the bundle's commit is printed).
set -euo pipefail
BUILD=${1:-build/gpu}
LOG=${GPU_CHECK_LOG:-gpu-check.log}
PARITY_LOG=${LOG%.log}-parity.log
exec > >(tee "$LOG") 2>&1
step() { printf '\n=== %s (%s)\n' "$1" "$(date -u +%H:%M:%S)"; }
BUDGET=${GPU_CHECK_BUDGET_S:-540}
START=$SECONDS
# limit CAP: prints the seconds a check may take (its cap, or what is left of
# the budget), or fails when under 20 s are left.
limit() {
  local left=$((BUDGET - (SECONDS - START)))
  [ "$left" -ge 20 ] || return 1
  echo $((left < $1 ? left : $1))
}

step "device"
nvidia-smi --query-gpu=name,memory.total,driver_version,compute_cap --format=csv || true
export PATH=/usr/local/cuda/bin:$PATH

if [ -n "${GPU_BUNDLE:-}" ]; then
step "unpack $GPU_BUNDLE/bundle.tar.xz (no build)"
UNPACKED=$(mktemp -d)
if command -v xz > /dev/null; then
  xz -dc "$GPU_BUNDLE/bundle.tar.xz" | tar -C "$UNPACKED" -xf -
else  # an image without xz-utils: Python's lzma
  python3 -c 'import lzma, shutil, sys; shutil.copyfileobj(lzma.open(sys.argv[1]), sys.stdout.buffer)' \
    "$GPU_BUNDLE/bundle.tar.xz" | tar -C "$UNPACKED" -xf -
fi
echo "bundle of commit $(cat "$UNPACKED/bundle/COMMIT"), glibc $(cat "$UNPACKED/bundle/glibc/VERSION");" \
  "this tree: $(git rev-parse HEAD 2>/dev/null || echo 'not a git checkout'); this machine: $(getconf GNU_LIBC_VERSION 2>/dev/null || echo '?')"
DAMSPH=("$UNPACKED/bundle/run" damsph)
TESTS=("$UNPACKED/bundle/run" damsph_tests)
# The tests read the cases of this tree and start damsph through the bundle.
export DAMSPH_TEST_SOURCE_DIR=$PWD DAMSPH_TEST_BINARY="$UNPACKED/bundle/run damsph"
else
DAMSPH=("$BUILD/damsph")
TESTS=("$BUILD/damsph_tests")
fi

if [ -z "${GPU_BUNDLE:-}" ] && [ "${SKIP_BUILD:-0}" != 1 ]; then
step "configure and build ($BUILD)"
mkdir -p "$BUILD"
if ! cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DDAMSPH_BUILD_FUZZ=OFF -DDAMSPH_BUILD_BENCH=OFF \
    -DCMAKE_CUDA_ARCHITECTURES="90-real;90-virtual" > "$BUILD/configure.log" 2>&1; then
  tail -20 "$BUILD/configure.log"
  echo "FAIL: CMake could not configure (missing Debian packages? see scripts/install-deps.sh)"; exit 1
fi
grep "damsph:" "$BUILD/configure.log"
grep -q "CUDA backend ON" "$BUILD/configure.log" || { echo "FAIL: CMake did not enable the CUDA backend"; exit 1; }
cmake --build "$BUILD" -j "$(nproc)" --target damsph damsph_tests
fi

# From here on a failed check is reported and the next one still runs.
FAILED=()
# run_check NAME CAP COMMAND...: COMMAND under timeout, within the budget.
run_check() {
  local name=$1 cap=$2 t
  shift 2
  if ! t=$(limit "$cap"); then echo "NOT RUN: $name (time budget of ${BUDGET} s spent)"; FAILED+=("$name-not-run"); return 1; fi
  timeout "$t" "$@" || { echo "FAIL: $name (exit $?)"; FAILED+=("$name"); return 1; }
}

step "backend parity (CPU oracle vs CUDA)"
run_check parity 300 "${TESTS[@]}" --gtest_filter='Backends/BackendParity.*:CudaBackend.*' \
  > >(tee "$PARITY_LOG") || true
sleep 1  # the tee of the parity log
if grep -q "SKIPPED \].*cuda" "$PARITY_LOG"; then echo "FAIL: the cuda parity tests were skipped on a GPU machine"; FAILED+=(parity-skipped); fi

step "2D dam break on the GPU through the program"
RUN_OUT=$(mktemp -d)/dambreak-2d
if run_check run 120 "${DAMSPH[@]}" run cases/dambreak-2d.xml -o "$RUN_OUT" --backend cuda --tmax 0.2 -q; then
  test -f "$RUN_OUT/snapshots/part_0004.h5" || { echo "FAIL: snapshot 4 missing"; FAILED+=(run-snapshots); }
  tail -2 "$RUN_OUT/run.log"
fi

step "the Turin breach at 3 cm, dp 0.015, flood walls (mDBC slip 1, bed friction) on the GPU"
# validation/cases/turin-breach.xml to 0.5 s (153,940 particles, 4,688 steps
# on the CPU): the volume the breach passed, beside the CPU's on the 2-core
# VM (9.618 L, the full breach; docs/validation.md section 9). A sanity
# bound of 5 %, not a parity one (the parity is the tests'): the runs part
# chaotically within a few hundred steps, which moves a volume summed over
# 0.5 s by about 1 % (the discharge of 0.025 s windows scatters by 6 %
# about its mean, 20 windows), while a missing wall or friction term moves
# it by tens of per cent.
BREACH_OUT=$(mktemp -d)/turin-breach
if run_check turin-breach 150 "${DAMSPH[@]}" run validation/cases/turin-breach.xml --dp 0.015 -o "$BREACH_OUT" \
    --backend cuda -q; then
  tail -2 "$BREACH_OUT/run.log"
  "${DAMSPH[@]}" flow "$BREACH_OUT" --boxes validation/cases/turin-breach.boxes > /dev/null || FAILED+=(turin-breach-flow)
  tail -3 "$BREACH_OUT/flow/flow_reservoir.csv" || true
  if python3 -c 'import numpy' 2> /dev/null &&
      python3 scripts/breach_volumes.py "$BREACH_OUT" --tmax 0.5 --csv "$BREACH_OUT/volumes.csv"; then
    python3 - "$BREACH_OUT/volumes.csv" <<'PY' || FAILED+=(turin-breach-volume)
import csv, sys
v = float(list(csv.reader(open(sys.argv[1])))[1][4])  # the run's volume by 0.5 s (L)
print(f"GPU {v:.3f} L, CPU 9.618 L: {100 * (v / 9.618 - 1):+.2f} %")
sys.exit(0 if abs(v / 9.618 - 1) <= 0.05 else 1)
PY
  else
    echo "no volume table (python3 without numpy here, or breach_volumes.py failed): the volume is (particles at t = 0 - at t = 0.5) x 0.015^3 x 2 (m3)"
  fi
fi

step "SPHERIC Test 2 benchmark, CUDA (mixed pair precision, the default)"
run_check bench 300 "${DAMSPH[@]}" bench --backend cuda --case cases/spheric-dambreak-3d.xml \
  --dp 0.02 --dp 0.0053 --steps 100 || true
step "SPHERIC Test 2 benchmark, CUDA, double pair terms (for the ratio)"
run_check bench-double 180 "${DAMSPH[@]}" bench --backend cuda --case cases/spheric-dambreak-3d.xml \
  --dp 0.0053 --steps 50 --precision double || true

step "compute-sanitizer memcheck: out-of-bounds device memory accesses"
SAN=$(command -v compute-sanitizer || echo /usr/local/cuda/bin/compute-sanitizer)
if [ -x "$SAN" ]; then
  run_check memcheck-2d 120 "$SAN" --tool memcheck --target-processes all --error-exitcode 9 \
    "${DAMSPH[@]}" run cases/dambreak-2d.xml -o "$(mktemp -d)/memcheck" --backend cuda --tmax 0.01 -q || true
  run_check memcheck-3d 240 "$SAN" --tool memcheck --target-processes all --error-exitcode 9 "${TESTS[@]}" \
    --gtest_filter='Backends/BackendParity.DamBreak3DVerletWithLiftingGate/cuda' || true
else
  echo "compute-sanitizer not found: skipped"
fi

step "done: send $LOG back"
if [ ${#FAILED[@]} -gt 0 ]; then echo "FAILED: ${FAILED[*]}"; exit 1; fi
echo "all checks passed"
