#!/usr/bin/env bash
# README command 2: install dependencies, build everything, run every test (CTest, under Xvfb so the
# GUI and 3D-view tests get a display). Exits non-zero when any test fails.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
# Every C++ file as .clang-format says (Debian clang-format-14); fix with scripts/format.sh.
cxx_files() {
  if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files -z '*.cpp' '*.h'
  else  # an unpacked source tree without .git
    find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.h' \) -print0
  fi
}
if ! cxx_files | xargs -0 clang-format-14 --dry-run --Werror; then
  echo "test.sh: the files above differ from .clang-format; run scripts/format.sh" >&2
  exit 1
fi
cmake --preset default
cmake --build --preset default
xvfb-run -a -s "-screen 0 1920x1080x24" ctest --preset default "$@"
