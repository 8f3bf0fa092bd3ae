#!/usr/bin/env bash
# Installs the Debian 12 packages damsph needs to build, test and plot.
# Does nothing when they are all present already.
set -euo pipefail
packages=(build-essential cmake git pkg-config libomp-dev libpugixml-dev libcli11-dev libfmt-dev
          libhdf5-dev hdf5-tools libgdal-dev gdal-bin libgtest-dev libgmock-dev libbenchmark-dev
          python3 python3-numpy python3-h5py python3-matplotlib
          python3-pil  # Pillow: the report's GIF animation (matplotlib's PillowWriter)
          clang-14 libclang-rt-14-dev  # clang: the libFuzzer target of the case reader
          python3-vtk9  # VTK's own readers check the .vtp/.vtu files damsph writes (tests)
          libsimde-dev  # SIMDe: the tests run the AVX-512 row filters on CPUs without AVX-512
          libopencv-dev  # OpenCV 4.6: the laboratory image pipeline (src/lab)
          openmpi-bin libopenmpi-dev  # OpenMPI 4.1: runs over several processes (src/parallel)
          libhdf5-openmpi-dev)  # HDF5 over MPI-IO: the ranks write each output file together
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "Installing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
