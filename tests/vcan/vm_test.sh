#!/usr/bin/env bash
# One VM test for ctest: build the initramfs into OUT_DIR, boot it, pass on VCAN-RESULT: PASS.
#   tests/vcan/vm_test.sh OUT_DIR [build_vm.sh options and binaries...]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=$1
shift
start=$EPOCHREALTIME
"$here/build_vm.sh" -o "$out" "$@"
rc=0
"$here/run_vm.sh" -t "${ADCS_VM_TIMEOUT:-300}" "$out" || rc=$?
echo "vm_test.sh: total wall time (initramfs + VM) $(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }') s"
exit "$rc"
