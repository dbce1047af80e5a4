#!/usr/bin/env bash
# Timings of `cmesh oneform --json` (best of 3 runs each) on the shared meshes and a generated 100k-vertex
# genus-2 surface. Run on an otherwise idle machine; needs a build in ./build (or $CM_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
cmesh="${CM_BUILD_DIR:-build}/bin/cmesh"
data=../shared/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cmesh" generate --genus 2 --resolution 110 -o "$tmp/genus2-100k.vtp" >/dev/null
inputs=("$tmp/genus2-100k.vtp")
for f in g1_kitten.obj g2_eight_gu.obj g4_fertility.off; do
  [ -f "$data/$f" ] && inputs+=("$data/$f")
done
for input in "${inputs[@]}"; do
  for run in 1 2 3; do "$cmesh" oneform "$input" --json; done | /usr/bin/python3 -c '
import sys
sys.path.insert(0, "scripts")
from json_runs import fastest_run
best = fastest_run()
t = best["timings_ms"]
print("%-28s V=%-7d genus %d  total %7.1f ms  factorization %6.1f  topology %6.1f  solve %6.1f  read %6.1f  total/factorization %.2f" % (
    sys.argv[1], best["vertices"], best["genus"], t["total"], t["factorization"], t["topology"], t["solve"], t["read"], t["total"] / t["factorization"]))
' "$(basename "$input")"
done
