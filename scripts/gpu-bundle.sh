#!/usr/bin/env bash
# Packs what scripts/gpu-check.sh runs into one file, for a GPU machine that
# has none of damsph's Debian packages and no network (the device machines
# lent to this project: an image with nvcc, CMake and the NVIDIA driver, but
# no HDF5, GDAL, pugixml, fmt or GoogleTest, so damsph cannot be built
# there). From the repository root, on a Debian 12 machine with the
# release build (`make build`, which compiles the CUDA backend for sm_90 +
# PTX whenever nvcc is installed):
#   scripts/gpu-bundle.sh [BUILD_DIR]          (default build/release)
# writes gpu-bundle/bundle.tar.xz (about 45 MB; git-ignored): damsph and
# damsph_tests, every shared library they load (glibc and its loader
# included, so the device's own glibc may be older) and `run`, which starts
# either with them. On the GPU machine, in a copy of the tree that holds
# gpu-bundle/ (the device tool's `carry`):
#   GPU_BUNDLE=gpu-bundle scripts/gpu-check.sh
# unpacks it and runs every check with the bundled programs, no build.
set -euo pipefail
BUILD=${1:-build/release}
OUT=gpu-bundle
# The programs of this tree: brought up to date first (nothing to do when they are).
test -f "$BUILD/CMakeCache.txt" || { echo "gpu-bundle: $BUILD is not configured: make build first"; exit 1; }
cmake --build "$BUILD" -j "$(nproc)" --target damsph damsph_tests > /dev/null
for program in damsph damsph_tests; do
  test -x "$BUILD/$program" || { echo "gpu-bundle: $BUILD/$program missing: build first (make build)"; exit 1; }
done
grep -q '^CMAKE_CUDA_COMPILER:[A-Z]*=.*nvcc' "$BUILD/CMakeCache.txt" ||
  { echo "gpu-bundle: $BUILD was configured without the CUDA backend (no nvcc)"; exit 1; }
grep '^CMAKE_CUDA_ARCHITECTURES' "$BUILD/CMakeCache.txt" || true

STAGE=$(mktemp -d)
trap 'rm -rf "$STAGE"' EXIT
mkdir -p "$STAGE/bundle/lib" "$STAGE/bundle/glibc" "$STAGE/bundle/gcc"
cp "$BUILD/damsph" "$BUILD/damsph_tests" "$STAGE/bundle/"
# The libraries the loader resolves for both programs; glibc's apart, so that
# `run` can leave them out where the machine's own glibc is new enough.
# (The driver's libcuda.so.1 is not among them: the CUDA runtime is linked
# statically and opens the machine's libcuda when the first call needs it.)
is_glibc() {
  case "$(basename "$1")" in
    ld-linux-x86-64.so.2 | libc.so.6 | libm.so.6 | libdl.so.2 | libpthread.so.0 | librt.so.1 | libresolv.so.2) return 0 ;;
  esac
  return 1
}
# GCC's C++ and OpenMP runtimes apart too: where the machine's glibc is new
# enough, its own (newer) ones are preferred, which tools that preload
# libraries into the programs (compute-sanitizer) may need.
is_gcc_runtime() {
  case "$(basename "$1")" in
    libstdc++.so.6 | libgcc_s.so.1 | libgomp.so.1) return 0 ;;
  esac
  return 1
}
LIBS=$( (ldd "$BUILD/damsph"; ldd "$BUILD/damsph_tests") | awk '/=> \// {print $3} /^\t\/lib64\/ld-linux/ {print $1}' | sort -u)
# glibc's stubs (libdl, libpthread, librt: merged into libc since 2.34) are
# still what the driver's libcuda asks for: they must come from the same glibc.
LIBC_DIR=$(dirname "$(ldd "$BUILD/damsph" | awk '/libc.so.6/ {print $3}')")
for stub in libdl.so.2 libpthread.so.0 librt.so.1; do LIBS="$LIBS $LIBC_DIR/$stub"; done
for lib in $LIBS; do
  case "$(basename "$lib")" in libcuda.so* | libnvidia-*) continue ;; esac
  if is_glibc "$lib"; then
    cp -L "$lib" "$STAGE/bundle/glibc/"
  elif is_gcc_runtime "$lib"; then
    cp -L "$lib" "$STAGE/bundle/gcc/"
  else
    cp -L "$lib" "$STAGE/bundle/lib/"
    strip --strip-unneeded "$STAGE/bundle/lib/$(basename "$lib")" 2>/dev/null || true
  fi
done
test -f "$STAGE/bundle/glibc/ld-linux-x86-64.so.2" || { echo "gpu-bundle: the loader was not found"; exit 1; }
GLIBC_VERSION=$(getconf GNU_LIBC_VERSION | awk '{print $2}')
echo "$GLIBC_VERSION" > "$STAGE/bundle/glibc/VERSION"
git rev-parse HEAD > "$STAGE/bundle/COMMIT" 2>/dev/null || echo unknown > "$STAGE/bundle/COMMIT"
cat > "$STAGE/bundle/run" <<'RUN'
#!/bin/sh
# run PROGRAM [ARGS...]: damsph or damsph_tests of this bundle with its own
# libraries. With the machine's glibc at least as new as the bundle's, the
# program runs under the machine's loader, with the machine's C++ runtime
# where it has one (so that tools that preload their own libraries,
# compute-sanitizer, find the glibc and libstdc++ they were built for);
# otherwise under the bundle's loader with the bundle's glibc and runtime.
# The driver's libcuda.so.1 is looked up in the machine's library
# directories as well.
here=$(dirname "$(readlink -f "$0")")
program=$1
shift
system=/usr/local/nvidia/lib64:/usr/local/nvidia/lib:/usr/lib/x86_64-linux-gnu:/lib/x86_64-linux-gnu:/usr/lib64:/lib64
ours=$(cat "$here/glibc/VERSION")
theirs=$(getconf GNU_LIBC_VERSION 2>/dev/null | awk '{print $2}')
newest=$(printf '%s\n%s\n' "$ours" "${theirs:-0}" | sort -V | tail -1)
if [ -n "$theirs" ] && [ "$newest" = "$theirs" ] && [ -z "${GPU_BUNDLE_OWN_GLIBC:-}" ]; then
  LD_LIBRARY_PATH="$here/lib:$system:$here/gcc${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$here/$program" "$@"
fi
exec "$here/glibc/ld-linux-x86-64.so.2" --library-path "$here/glibc:$here/gcc:$here/lib:$system" "$here/$program" "$@"
RUN
chmod +x "$STAGE/bundle/run"
mkdir -p "$OUT"
tar -C "$STAGE" -cf - bundle | xz -T0 -6 > "$OUT/bundle.tar.xz.part"
mv "$OUT/bundle.tar.xz.part" "$OUT/bundle.tar.xz"
echo "gpu-bundle: $OUT/bundle.tar.xz ($(du -h "$OUT/bundle.tar.xz" | cut -f1), glibc $GLIBC_VERSION, commit $(cat "$STAGE/bundle/COMMIT"))"
