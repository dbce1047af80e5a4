#!/usr/bin/env bash
# Installs the Debian 12 packages ConformalMeshing needs (ParaView 5.11 with its VTK 9.2, Eigen, TetGen, GoogleTest,
# Google Benchmark, Xvfb). Safe to run again: it installs only what is missing. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  paraview paraview-dev python3-paraview
  # paraview-dev's CMake config needs these but does not pull them in (DESIGN.md §5)
  mpi-default-dev libutfcpp-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libswresample-dev
  liblzma-dev liblz4-dev libdouble-conversion-dev
  libpng-dev libx11-dev libglew-dev libgl-dev libjpeg-dev libtiff-dev
  libnetcdf-dev libhdf5-mpi-dev
  libeigen3-dev libtet1.5-dev libgtest-dev libbenchmark-dev
  # SuiteSparse CHOLMOD for cm::SparseCholesky, with OpenBLAS as the BLAS (with the reference BLAS it is no faster)
  libsuitesparse-dev libopenblas0-pthread
  # libFuzzer targets (scripts/fuzz.sh): clang 14 with its sanitizer and fuzzer runtimes
  clang libclang-rt-14-dev
  gmsh  # only for the test that Gmsh reads our .msh files back
  python3-numpy  # scripts/corpus.py (the damaged surfaces of the corpus)
  xvfb xauth
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done"
