#!/usr/bin/env bash
# The CUDA backend's checks on a machine with an NVIDIA GPU (written for one
# H100; a few minutes in all). From the repository root:
#   scripts/gpu-check.sh [BUILD_DIR]        (default build/gpu)
# 1. configures and builds damsph and its tests with the CUDA backend
#    (sm_90 + PTX), failing if CMake does not find nvcc;
# 2. runs the backend parity tests: the cuda stamp must PASS (not SKIP);
# 3. runs the 2D dam break through the program on the GPU (snapshots are
#    written on a host thread while the GPU steps) and checks its outputs;
# 4. runs the 3D parity case and a short 2D run under compute-sanitizer's
#    memcheck;
# 5. benchmarks the SPHERIC Test 2 dam break (cases/spheric-dambreak-3d.xml:
#    Verlet, Wendland, h = 2 dp, Molteni 0.1, alpha 0.02, DBC, CFL 0.2) at
#    dp 0.02 (119,809 particles) and dp 0.0053 (5,075,903), 100 timed steps
#    each: ms per step, particle-steps/s and GPU bytes per particle
#    (cudaMemGetInfo). Targets (issue 6): <= 6 ms/step, <= 100 B/particle.
#    Then dp 0.0053 with double pair terms (--precision double), 50 steps.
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
step "backend parity (CPU oracle vs CUDA)"
if ! timeout 300 "${TESTS[@]}" --gtest_filter='Backends/BackendParity.*:CudaBackend.*' | tee "$PARITY_LOG"; then
  FAILED+=(parity)
fi
if grep -q "SKIPPED \].*cuda" "$PARITY_LOG"; then echo "FAIL: the cuda parity tests were skipped on a GPU machine"; FAILED+=(parity-skipped); fi

step "2D dam break on the GPU through the program"
OUT=$(mktemp -d)/dambreak-2d
if timeout 120 "${DAMSPH[@]}" run cases/dambreak-2d.xml -o "$OUT" --backend cuda --tmax 0.2 -q; then
  test -f "$OUT/snapshots/part_0004.h5" || { echo "FAIL: snapshot 4 missing"; FAILED+=(run-snapshots); }
  tail -2 "$OUT/run.log"
else
  FAILED+=(run)
fi

step "compute-sanitizer memcheck: out-of-bounds device memory accesses"
SAN=$(command -v compute-sanitizer || echo /usr/local/cuda/bin/compute-sanitizer)
if [ -x "$SAN" ]; then
  timeout 240 "$SAN" --tool memcheck --target-processes all --error-exitcode 9 "${TESTS[@]}" \
    --gtest_filter='Backends/BackendParity.DamBreak3DVerletWithLiftingGate/cuda' | tail -5 || FAILED+=(memcheck-3d)
  timeout 120 "$SAN" --tool memcheck --target-processes all --error-exitcode 9 "${DAMSPH[@]}" run cases/dambreak-2d.xml \
    -o "$(mktemp -d)/memcheck" --backend cuda --tmax 0.01 -q | tail -5 || FAILED+=(memcheck-2d)
else
  echo "compute-sanitizer not found: skipped"
fi

step "SPHERIC Test 2 benchmark, CUDA (mixed pair precision, the default)"
timeout 420 "${DAMSPH[@]}" bench --backend cuda --case cases/spheric-dambreak-3d.xml \
  --dp 0.02 --dp 0.0053 --steps 100 || FAILED+=(bench)
step "SPHERIC Test 2 benchmark, CUDA, double pair terms (for the ratio)"
timeout 300 "${DAMSPH[@]}" bench --backend cuda --case cases/spheric-dambreak-3d.xml \
  --dp 0.0053 --steps 50 --precision double || FAILED+=(bench-double)

step "done: send $LOG back"
if [ ${#FAILED[@]} -gt 0 ]; then echo "FAILED: ${FAILED[*]}"; exit 1; fi
echo "all checks passed"
