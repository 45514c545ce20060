#!/usr/bin/env bash
# The harness must not pass what did not pass: run_vm.sh has to exit non-zero when the
# in-VM script fails, when the VM prints no result line, and when the VM hangs.
#   tests/vcan/vm_harness_selfcheck.sh OUT_DIR
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$1
mkdir -p "$out"
fails=0

# expect NAME TIMEOUT MESSAGE SCRIPT_BODY: run_vm.sh must fail and print MESSAGE.
expect() {
  local name=$1 t=$2 msg=$3 body=$4 rc=0
  printf '%s\n' "$body" >"$out/$name.sh"
  "$here/build_vm.sh" -o "$out/$name" -s "$out/$name.sh" || { echo "FAIL $name: build"; fails=1; return; }
  "$here/run_vm.sh" -t "$t" "$out/$name" >"$out/$name.out" 2>&1 || rc=$?
  if [ "$rc" -eq 0 ]; then
    echo "FAIL $name: run_vm.sh passed"; fails=1
  elif ! grep -q "$msg" "$out/$name.out"; then
    echo "FAIL $name: no '$msg' in output"; tail -n 5 "$out/$name.out"; fails=1
  else
    echo "ok   $name: run_vm.sh exit $rc, '$(grep "run_vm.sh: FAIL" "$out/$name.out")'"
  fi
}

expect script_fails 300 "VCAN-RESULT: FAIL test script exited" 'echo "failing on purpose"; exit 3'
expect no_result 300 "printed no VCAN-RESULT line" 'poweroff -f; sleep 10'
expect hangs 20 "timed out" 'sleep 1000'
exit "$fails"
