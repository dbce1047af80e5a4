#!/usr/bin/env bash
# Configures and builds ConformalMeshing (Release) into ./build, or into $CM_BUILD_DIR.
# Extra CMake arguments may follow, e.g. scripts/build.sh -DCM_ENABLE_SANITIZERS=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir="${CM_BUILD_DIR:-build}"
cmake -S . -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE="${CM_BUILD_TYPE:-Release}" \
  -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk \
  -DPython3_EXECUTABLE=/usr/bin/python3 \
  "$@"
cmake --build "$build_dir" -j "${CM_JOBS:-2}"
