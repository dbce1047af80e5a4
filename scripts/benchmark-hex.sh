#!/usr/bin/env bash
# Timings of `cmesh hex --json` (the whole chain: Strebel meridians, sweepable quads, sweep; best of 3 runs) on
# the shared genus-1 meshes at about 5000 boundary quads and on a generated torus. Run on an otherwise idle
# machine; needs a build in ./build (or $CM_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
cmesh="${CM_BUILD_DIR:-build}/bin/cmesh"
data=../shared/data
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cmesh" generate --genus 1 --resolution 60 -o "$tmp/torus.vtp" >/dev/null
inputs=("$tmp/torus.vtp")
for f in g1_kitten.obj g1_torus_gu.obj; do
  [ -f "$data/$f" ] && inputs+=("$data/$f")
done
for input in "${inputs[@]}"; do
  for run in 1 2 3; do "$cmesh" hex "$input" --target-quads 5000 --json; done | /usr/bin/python3 -c '
import sys
sys.path.insert(0, "scripts")
from json_runs import fastest_run
best = fastest_run()
t = best["timings_ms"]
print("%-16s %5d quads %6d hexes  total %7.1f ms  strebel %6.1f  quads %6.1f  sweep %6.1f (structure %5.1f placement %6.1f [tetgen %5.1f] untangle %6.1f)  min/mean SJ %.3f/%.3f  inverted %d  volume error %+.2f%%" % (
    sys.argv[1], best["boundary_quads"], best["hexes"], t["total"], t["strebel"], t["quads"], t["sweep"],
    t["sweep_structure"], t["sweep_placement"], t["tetgen"], t["sweep_untangle"], best["min_scaled_jacobian"],
    best["mean_scaled_jacobian"], best["inverted"], 100 * best["volume_relative_error"]))
' "$(basename "$input")"
done
