#!/usr/bin/env bash
# The whole test suite: set up, build, run every CTest test. Tests labelled "gl" need an X
# server with OpenGL and run under xvfb-run; the others run with no display at all.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
bash scripts/setup.sh
BUILD_DIR=${HEXAFLY_BUILD_DIR:-build}
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$(mktemp -d)}
export LP_NUM_THREADS=2
cd "$BUILD_DIR"
log=$(mktemp)
ctest --output-on-failure -j "$(nproc)" -LE gl | tee "$log"
if ctest -N -L gl | grep -q "Total Tests: [1-9]"; then
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure -L gl | tee -a "$log"
fi
# One closing line for the whole suite (both runs passed, or set -e stopped us).
total=$(grep -o "tests failed out of [0-9]*" "$log" | awk '{s += $5} END {print s}')
echo "tests: ${total} passed, 0 failed"
rm -f "$log"
