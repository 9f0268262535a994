#!/usr/bin/env bash
# README "Testing": AddressSanitizer + UndefinedBehaviorSanitizer run. Installs dependencies, builds
# the `asan` preset (CMakePresets.json: RelWithDebInfo, -fsanitize=address,undefined, no GUI, into
# build-asan/) and runs every core/, devices/, app/ (and bench/ smoke) test under it.
# Exits non-zero when a test fails or when any process (a test or a drillcal-cli it starts) wrote a
# sanitizer report. Not part of scripts/test.sh (too long, see README); run it before every landing.
# Extra arguments go to ctest (e.g. -R '^core/').
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh

# Shared 2-core machine: one compile job, one test at a time, at low priority.
nice -n 10 cmake --preset asan
nice -n 10 cmake --build --preset asan

# Reports are found three ways, so one from a child process (a drillcal-cli a test starts) is
# caught even when the test only checks its exit code:
# - the test preset sends every ASan/LSan report to build-asan/sanitizer-report.<pid> (one file per
#   process that reported);
# - UBSan (a separate runtime with GCC, it ignores log_path) aborts the process (SIGABRT, not an
#   exit code a test expects) and writes to stderr, which CTest keeps for every test, passed or
#   not, in build-asan/Testing/Temporary/LastTest.log: that log is searched for reports too.
reports=build-asan/sanitizer-report
ctest_log=build-asan/Testing/Temporary/LastTest.log
rm -f "$reports".* "$ctest_log"

# Excluded from this run:
# - installer/deb_unpacks_and_runs: it packages the build tree; a .deb of sanitizer-instrumented
#   binaries is not what ships (it would depend on libasan/libubsan), and the packaged binary runs
#   only `--version` and `cell-config check`, which the app/ tests run under the sanitizers anyway.
#   scripts/test.sh runs it on the normal build.
exclude='^installer/'

status=0
nice -n 10 ctest --preset asan -E "$exclude" "$@" || status=$?

shopt -s nullglob
found=("$reports".*)
if [ ${#found[@]} -gt 0 ]; then
  echo
  echo "test-sanitizers: ${#found[@]} sanitizer report file(s):"
  for f in "${found[@]}"; do
    echo "==== $f"
    cat "$f"
  done
  status=1
fi
pattern='runtime error:|ERROR: (Address|Leak|UndefinedBehavior)Sanitizer|SUMMARY: (Address|Leak|UndefinedBehavior)Sanitizer'
if [ -f "$ctest_log" ] && grep -Eq "$pattern" "$ctest_log"; then
  echo
  echo "test-sanitizers: sanitizer report(s) in the test output ($ctest_log):"
  grep -En -B2 -A20 "$pattern" "$ctest_log" | head -300
  status=1
fi
if [ "$status" -eq 0 ]; then
  echo "test-sanitizers: all tests passed, no sanitizer report"
else
  echo "test-sanitizers: FAILED (see above)"
fi
exit "$status"
