#!/usr/bin/env bash
# Builds with AddressSanitizer + UndefinedBehaviorSanitizer into ./build-asan and runs the whole suite under it:
# C++ and CLI tests with leak detection; Python, pvpython and pvbatch tests with the sanitizer runtimes preloaded
# (CPython itself keeps memory until exit, so leak detection is off for them); the offscreen rendering tests
# (ctest label `rendering`) without leak detection (LeakSanitizer reports small blocks calloc'ed by the X/GL stack
# there, e.g. 56 and 112 bytes from the Mesa driver). Extra arguments go to ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
CM_BUILD_DIR=build-asan CM_BUILD_TYPE=RelWithDebInfo ./scripts/build.sh -DCM_ENABLE_SANITIZERS=ON -DCM_SKIP_DIRS=
cd build-asan
run=()
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then run=(xvfb-run -a -s "-screen 0 1024x768x24"); fi
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ASAN_OPTIONS=detect_leaks=1 "${run[@]}" ctest --output-on-failure -j 2 -E '^(python|pvpython|paraview)\.' -LE rendering "$@"
preload="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)"
LD_PRELOAD="$preload" ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -R '^(python|pvpython|paraview)\.' "$@"
ASAN_OPTIONS=detect_leaks=0 "${run[@]}" ctest --output-on-failure -L rendering -E '^(python|pvpython|paraview)\.' "$@"
