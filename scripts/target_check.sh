#!/usr/bin/env bash
# Board-image checks run by ctest (tests/qemu/CMakeLists.txt). Usage:
#   target_check.sh selftest BOARD ELF            image's self-test passes under QEMU
#   target_check.sh run BOARD ELF SECONDS CYCLES  timed run reports CYCLES control cycles
#   target_check.sh must-fail-run BOARD ELF       image's (failing) self-test exits non-zero
#   target_check.sh must-fail-link BUILD TARGET PATTERN   building TARGET fails with PATTERN
#   target_check.sh size BOARD ELF                print the image's flash/RAM report
set -uo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$ROOT/scripts/lib.sh"
mode=$1
shift
case "$mode" in
  selftest)
    out=$(adcs_qemu "$1" "$2" selftest); rc=$?
    echo "$out"
    [ "$rc" = 0 ] || { echo "FAIL: qemu exit status $rc"; exit 1; }
    grep -q "^SELFTEST $1 PASS" <<<"$out" || { echo "FAIL: no 'SELFTEST $1 PASS' line"; exit 1; }
    ;;
  run)
    out=$(adcs_qemu "$1" "$2" "run $3"); rc=$?
    echo "$out"
    [ "$rc" = 0 ] || { echo "FAIL: qemu exit status $rc"; exit 1; }
    grep -q "control_cycles=$4 " <<<"$out" || { echo "FAIL: expected control_cycles=$4"; exit 1; }
    ;;
  must-fail-run)
    out=$(adcs_qemu "$1" "$2" selftest); rc=$?
    echo "$out"
    [ "$rc" != 0 ] || { echo "FAIL: a failing self-test exited 0"; exit 1; }
    echo "ok: failing self-test made qemu exit $rc"
    ;;
  must-fail-link)
    build=$1 target=$2 pattern=$3
    out=$(cmake --build "$build" --target "$target" 2>&1); rc=$?
    if [ "$rc" = 0 ]; then echo "FAIL: $target linked, but it breaks a flight rule"; exit 1; fi
    grep -q "IMAGE CHECK FAILED.*$pattern" <<<"$out" || { echo "$out" | tail -20; echo "FAIL: build failed without '$pattern'"; exit 1; }
    grep "IMAGE CHECK FAILED" <<<"$out"
    echo "ok: $target refused ($pattern)"
    ;;
  size)
    [ -f "$2.size.txt" ] || { echo "FAIL: no size report for $2 (image not built?)"; exit 1; }
    cat "$2.size.txt"
    ;;
  *) echo "target_check.sh: unknown mode $mode"; exit 2 ;;
esac
