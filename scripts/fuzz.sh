#!/usr/bin/env bash
# Build and run the libFuzzer harnesses of tests/fuzz/ (issue E deliverable 7).
#   scripts/fuzz.sh [--short] [--runs N | --seconds S] [--seeds] [HARNESS...]
# Configures build/fuzz with clang (-DADCS_FUZZ=ON, ASan+UBSan), builds the harnesses and
# runs each one for N executions (default 1e7; --short: 2e5 or 20 s, whichever first),
# all harnesses in parallel (ADCS_FUZZ_SERIAL=1 for one at a time).
# Seeds: tests/fuzz/corpus/<harness>/ (read only); new inputs go to build/fuzz/work/<harness>/,
# crash reproducers to build/fuzz/artifacts/. Prints one VERIFY row per harness.
# --seeds regenerates the checked-in seed corpora from valid encodings and exits.
# Exit status: 0 when every harness ran its executions with no crash or sanitizer report.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
BUILD="$ROOT/build/fuzz"
HARNESSES=(cfp_reassembly csp_header decoders)

runs=10000000
seconds=0
tier=full
seeds_only=0
selected=()
while [ $# -gt 0 ]; do
  case "$1" in
    --short) runs=200000; seconds=20; tier=reduced ;;
    --runs) runs="$2"; shift ;;
    --seconds) seconds="$2"; runs=0; shift ;;
    --seeds) seeds_only=1 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
    *) selected+=("$1") ;;
  esac
  shift
done
[ ${#selected[@]} -gt 0 ] || selected=("${HARNESSES[@]}")
for h in "${selected[@]}"; do
  case " ${HARNESSES[*]} " in
    *" $h "*) ;;
    *) echo "fuzz.sh: unknown harness '$h' (have: ${HARNESSES[*]})" >&2; exit 2 ;;
  esac
done

command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (./adcs setup): skipped" >&2; exit 77; }
if [ ! -f "$BUILD/build.ninja" ]; then
  cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DADCS_FUZZ=ON -DADCS_SANITIZE=ON >"$BUILD.configure.log" 2>&1 \
    || { cat "$BUILD.configure.log"; echo "fuzz.sh: configure failed" >&2; exit 2; }
fi
cmake --build "$BUILD" --target adcs_fuzz_all -j "${ADCS_JOBS:-2}" >"$BUILD/build.log" 2>&1 \
  || { tail -40 "$BUILD/build.log"; echo "fuzz.sh: build failed" >&2; exit 2; }

if [ "$seeds_only" = 1 ]; then
  for h in "${HARNESSES[@]}"; do
    rm -rf "$ROOT/tests/fuzz/corpus/$h"
    mkdir -p "$ROOT/tests/fuzz/corpus/$h"
  done
  "$BUILD/tests/fuzz/fuzz_gen_seeds" "$ROOT/tests/fuzz/corpus"
  echo "seeds written to tests/fuzz/corpus/"
  exit 0
fi

max_len() {
  case "$1" in
    csp_header) echo 64 ;;
    *) echo 512 ;;  # a 256-byte packet is 33 frames = 463 bytes of records
  esac
}

# run_one HARNESS: one libFuzzer run; writes "$BUILD/$h.result" (execs seconds exit-status).
run_one() {
  local h=$1 work="$BUILD/work/$1" log="$BUILD/$1.log" rc=0 start end execs
  mkdir -p "$work"
  local args=(-max_len="$(max_len "$h")" -timeout=10 -print_final_stats=1
              -artifact_prefix="$BUILD/artifacts/$h-")
  [ "$runs" != 0 ] && args+=(-runs="$runs")
  [ "$seconds" != 0 ] && args+=(-max_total_time="$seconds")
  echo "==> fuzz $h (${args[*]})"
  start=$(date +%s.%N)
  "$BUILD/tests/fuzz/fuzz_$h" "${args[@]}" "$work" "$ROOT/tests/fuzz/corpus/$h" >"$log" 2>&1 || rc=$?
  end=$(date +%s.%N)
  execs=$(awk '/stat::number_of_executed_units/{print $NF}' "$log" | tail -1)
  echo "${execs:-0} $(awk -v a="$start" -v b="$end" 'BEGIN{printf "%.1f", b-a}') $rc" >"$BUILD/$h.result"
}

status=0
mkdir -p "$BUILD/artifacts"
# The harnesses run in parallel (ADCS_FUZZ_SERIAL=1: one after the other).
pids=()
for h in "${selected[@]}"; do
  rm -f "$BUILD/$h.result"
  if [ "${ADCS_FUZZ_SERIAL:-0}" = 1 ]; then
    run_one "$h"
  else
    run_one "$h" &
    pids+=($!)
  fi
done
for p in "${pids[@]}"; do
  wait "$p" || true
done
for h in "${selected[@]}"; do
  log="$BUILD/$h.log"
  read -r execs wall rc <"$BUILD/$h.result" || { execs=0; wall=0; rc=99; }
  crashes=0
  if [ "$rc" != 0 ] || grep -qE 'ERROR: (AddressSanitizer|libFuzzer)|runtime error:|SUMMARY:' "$log"; then
    crashes=1
    tail -40 "$log"
  fi
  rate=$(awk -v n="$execs" -v w="$wall" 'BEGIN{printf "%.0f", (w > 0 ? n / w : 0)}')
  echo "    $h: $execs execs in $wall s ($rate execs/s wall), exit $rc, log $log"
  target="0 crashes"
  pass=PASS
  if [ "$tier" = full ] && [ "$runs" != 0 ]; then
    target=">= 1e7 execs, 0 crashes"
    [ "$execs" -ge 10000000 ] || pass=FAIL
  fi
  [ "$crashes" = 0 ] || pass=FAIL
  [ "$pass" = PASS ] || status=1
  echo "VERIFY|E.fuzz.$h|$execs execs, $crashes crashes|$target|$pass|$tier"
done
exit "$status"
