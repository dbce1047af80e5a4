#!/usr/bin/env bash
# Installs the Debian packages (when missing), builds Release into ./build and runs the main job on the embedded
# default input: a genus-2 surface the project generates itself. Results go to ./out.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
./scripts/build.sh >/dev/null
mkdir -p out
cmesh=build/bin/cmesh
"$cmesh" generate --genus 2 --resolution 60 -o out/default-genus2.vtp
"$cmesh" oneform out/default-genus2.vtp --json -o out/default-genus2-oneform.vtp \
  --cycles-out out/default-genus2-cycles.json | tee out/default-genus2-oneform.json
echo "run.sh: results in $(pwd)/out" >&2
