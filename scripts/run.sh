#!/usr/bin/env bash
# README command 1: install dependencies, build, and start the operator application (drillcal) on
# the built-in virtual cell. Without a display it runs it under Xvfb and writes a screenshot of
# every screen to build/screenshots instead (look at them with any image viewer).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
cmake --preset default
cmake --build --preset default
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec ./build/bin/drillcal "$@"
fi
echo "run.sh: no display (DISPLAY is not set): writing a screenshot of every screen to build/screenshots"
exec xvfb-run -a -s "-screen 0 1920x1080x24" ./build/bin/drillcal --screenshots build/screenshots "$@"
