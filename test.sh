#!/usr/bin/env bash
# Installs the Debian packages (when missing), builds Release into ./build and runs every test.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
./scripts/build.sh
cd "${CM_BUILD_DIR:-build}"
# Rendering tests need an X server; xvfb-run provides one where there is no display.
if [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
  exec xvfb-run -a -s "-screen 0 1024x768x24" ctest --output-on-failure -j 2 "$@"
fi
exec ctest --output-on-failure -j 2 "$@"
