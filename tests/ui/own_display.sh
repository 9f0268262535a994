#!/usr/bin/env bash
# Runs one UI test process on an X server of its own (Xvfb with a free display number chosen by
# the server itself, -displayfd, so parallel tests cannot race for one).
#
# Why: ctest -j2 under one xvfb-run put two test processes on one display. Without a window
# manager, the window a process shows takes the X input focus, so the other process's window
# lost activation mid-test and its keyboard shortcuts went nowhere (a review test failed under load
# and passed alone). With one server per process, focus and activation belong to the test alone.
set -uo pipefail
if ! command -v Xvfb >/dev/null; then
  echo "own_display.sh: Xvfb is not installed (scripts/bootstrap.sh installs xvfb)" >&2
  exit 1
fi
tmp=$(mktemp -d "${TMPDIR:-/tmp}/drillcal-xvfb.XXXXXX")
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$tmp/display" 2>"$tmp/xvfb.log" &
xvfb=$!
cleanup() {
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
for _ in $(seq 1 400); do  # up to 20 s on a loaded machine
  [ -s "$tmp/display" ] && break
  if ! kill -0 "$xvfb" 2>/dev/null; then
    echo "own_display.sh: Xvfb did not start:" >&2
    cat "$tmp/xvfb.log" >&2
    exit 1
  fi
  sleep 0.05
done
if [ ! -s "$tmp/display" ]; then
  echo "own_display.sh: Xvfb gave no display number within 20 s" >&2
  exit 1
fi
export DISPLAY=":$(head -n 1 "$tmp/display")"
"$@"
