#!/usr/bin/env bash
# Installs the Debian packages (when missing), builds Release into ./build and runs the main job, `cmesh pipeline`,
# on the embedded default input (a genus-2 surface the project generates itself). Results go to ./out.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
./scripts/build.sh >/dev/null
mkdir -p out
run=()
# Pictures need an X server; use a virtual one where there is no display.
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then run=(xvfb-run -a -s "-screen 0 1024x768x24"); fi
"${run[@]}" build/bin/cmesh pipeline -o out "$@"
echo "run.sh: results in $(pwd)/out" >&2
