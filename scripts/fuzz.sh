#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz, docs/FUZZING.md) in build-fuzz/ with clang-14 and runs
# every fuzzer, one after the other, for SECONDS each (default 60), niced, on one core.
#   scripts/fuzz.sh [SECONDS] [NAME...]
# Environment: FUZZ_RUNS=N also stops a fuzzer after N executions; FUZZ_MERGE=1 merges what each run
# found into tests/fuzz/corpus/<name> (-merge=1: only inputs that add coverage); FUZZ_BUILD_DIR.
# Each fuzzer works on a copy of its corpus in build-fuzz/fuzz-work/<name>; crashes, leaks and
# timeouts are written to build-fuzz/fuzz-artifacts/<name>/ and make the script fail.
set -euo pipefail

SECONDS_EACH="${1:-60}"
shift || true
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${FUZZ_BUILD_DIR:-$ROOT/build-fuzz}"
CORPUS="$ROOT/tests/fuzz/corpus"

if [ ! -f "$BUILD/build.ninja" ]; then
  CC=clang-14 CXX=clang++-14 nice -n 10 cmake -S "$ROOT" -B "$BUILD" -G Ninja -DDRILLCAL_FUZZ=ON \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRILLCAL_BUILD_GUI=OFF
fi

if [ $# -gt 0 ]; then
  NAMES=("$@")
else
  NAMES=()
  for d in "$CORPUS"/*/; do NAMES+=("$(basename "$d")"); done
fi

TARGETS=()
for n in "${NAMES[@]}"; do TARGETS+=("${n}_fuzz"); done
nice -n 10 cmake --build "$BUILD" -j1 --target "${TARGETS[@]}"

failed=()
printf '%-16s %12s %8s %s\n' harness executions seconds result
for n in "${NAMES[@]}"; do
  work="$BUILD/fuzz-work/$n"
  art="$BUILD/fuzz-artifacts/$n"
  mkdir -p "$work" "$art"
  cp -n "$CORPUS/$n"/* "$work"/ 2>/dev/null || true
  log="$BUILD/fuzz-artifacts/$n.log"
  args=(-max_total_time="$SECONDS_EACH" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -artifact_prefix="$art/")
  if [ -n "${FUZZ_RUNS:-}" ]; then args+=(-runs="$FUZZ_RUNS"); fi
  rc=0
  nice -n 10 "$BUILD/bin/${n}_fuzz" "${args[@]}" "$work" >"$log" 2>&1 || rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  secs=$(sed -n 's/.*Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  result=ok
  if [ "$rc" -ne 0 ]; then
    result="FAILED (rc $rc, see $log)"
    failed+=("$n")
  fi
  printf '%-16s %12s %8s %s\n' "$n" "${execs:-?}" "${secs:-?}" "$result"
  if [ "$rc" -eq 0 ] && [ "${FUZZ_MERGE:-0}" = 1 ]; then
    # Seeds and reproducers stay; of everything else only what adds edge coverage to them.
    fresh="$BUILD/fuzz-merge/$n"
    rm -rf "$fresh"
    mkdir -p "$fresh"
    find "$CORPUS/$n" -maxdepth 1 -type f \( -name 'seed_*' -o -name 'regress_*' \) \
      -exec cp {} "$fresh"/ \;
    nice -n 10 "$BUILD/bin/${n}_fuzz" -merge=1 -use_counters=0 -rss_limit_mb=2048 \
      "$fresh" "$CORPUS/$n" "$work" >"$BUILD/fuzz-artifacts/$n.merge.log" 2>&1
    find "$CORPUS/$n" -maxdepth 1 -type f ! -name 'seed_*' ! -name 'regress_*' -delete
    cp -n "$fresh"/* "$CORPUS/$n"/
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: failures in ${failed[*]}" >&2
  exit 1
fi
