#!/usr/bin/env bash
# README command 2: install dependencies, build everything, run every test (CTest, under Xvfb so the
# GUI and 3D-view tests get a display). Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
cmake --preset default
cmake --build --preset default
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset default "$@"
