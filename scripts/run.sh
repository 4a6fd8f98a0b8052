#!/usr/bin/env bash
# The main job: set up, build, then open the workbench where a display exists, or run the
# headless report of the paper's experiments and print where the results are.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
BUILD_DIR=${HEXAFLY_BUILD_DIR:-build}
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec "$BUILD_DIR/app/hexafly" "$@"
else
  exec "$BUILD_DIR/app/hexafly" --headless paper "$@"
fi
