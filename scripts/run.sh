#!/usr/bin/env bash
# README command 1: install dependencies, build, and run the main job.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
cmake --preset default
cmake --build --preset default
exec ./build/bin/drillcal-cli reproduce-paper "$@"
