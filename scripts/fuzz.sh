#!/usr/bin/env bash
# Builds the libFuzzer targets (Testing/Fuzz) with clang, ASan and UBSan into ./build-fuzz (or $CM_FUZZ_BUILD_DIR)
# and runs each for SECONDS (default 30) on seed corpora made from ../shared/data and the repository's test files
# (scripts/fuzz_seeds.py: native files, conversions to every format, truncated and mutated copies).
# Pass: no crash, no hang (-timeout=1: more than 1 s on one input), no sanitizer report, no out-of-memory.
# Findings go to build-fuzz/fuzz/artifacts/<target>/; a summary with executions and coverage per target to
# build-fuzz/fuzz/summary.txt. Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   (targets: cmFuzzRead_obj, ...)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
shift || true
build="${CM_FUZZ_BUILD_DIR:-build-fuzz}"
shared="${CM_SHARED_DATA_DIR:-$(cd .. && pwd)/shared/data}"

if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DVTK_DIR=/usr/lib/x86_64-linux-gnu/cmake/paraview-5.11/vtk -DPython3_EXECUTABLE=/usr/bin/python3 \
    -DCM_ENABLE_FUZZING=ON -DCM_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" --target cmFuzzTargets -j "${CM_JOBS:-2}"

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(cmFuzzRead_off cmFuzzRead_m cmFuzzRead_obj cmFuzzRead_ply cmFuzzRead_stl cmFuzzRead_vtk
    cmFuzzRead_vtp cmFuzzRead_vtu cmFuzzValidateSurface cmFuzzArguments)
fi

work="$build/fuzz"
mkdir -p "$work"
rm -rf "$work/seeds"
python3 scripts/fuzz_seeds.py "$shared" "$PWD" "$work/seeds"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/Testing/Fuzz/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
summary="$work/summary.txt"
: >"$summary"
failed=0
for target in "${targets[@]}"; do
  case "$target" in
    cmFuzzRead_*) seeds="$work/seeds/${target#cmFuzzRead_}" ;;
    cmFuzzValidateSurface) seeds="$work/seeds/validate" ;;
    cmFuzzArguments) seeds="$work/seeds/arguments" ;;
    *) echo "fuzz: unknown target $target" >&2; exit 2 ;;
  esac
  corpus="$work/corpus/$target"
  artifacts="$work/artifacts/$target/"
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  log="$work/$target.log"
  set +e
  # New interesting inputs go to $corpus (kept between runs); the seeds are read only.
  "$build/bin/$target" "$corpus" "$seeds" -max_total_time="$seconds" -seed="${CM_FUZZ_SEED:-1}" -timeout=1 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1 || true)
  cov=$( (grep -o 'cov: [0-9]*' "$log" || true) | tail -1 | cut -d' ' -f2)
  ft=$( (grep -o 'ft: [0-9]*' "$log" || true) | tail -1 | cut -d' ' -f2)
  findings=$(find "$artifacts" -type f | wc -l)
  line="$(printf '%-24s %4ss  executions %-9s coverage %-6s features %-6s findings %s' "$target" "$seconds" \
    "${execs:-?}" "${cov:-?}" "${ft:-?}" "$findings")"
  if [ "$rc" -ne 0 ] || [ "$findings" -ne 0 ]; then
    failed=1
    line="$line  FAILED (exit $rc, see $log)"
    grep -m3 -E 'ERROR: |SUMMARY: |runtime error' "$log" >&2 || true
  fi
  echo "$line" | tee -a "$summary"
done
if [ "$failed" -ne 0 ]; then
  echo "fuzz: failures (inputs in $work/artifacts/)" >&2
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets passed ($seconds s each)"
