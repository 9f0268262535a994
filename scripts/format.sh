#!/usr/bin/env bash
# Formats every tracked C++ file as .clang-format says (the check in scripts/test.sh uses the same).
set -euo pipefail
cd "$(dirname "$0")/.."
git ls-files -z '*.cpp' '*.h' | xargs -0 clang-format-14 -i
