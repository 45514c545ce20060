#!/usr/bin/env bash
# Boot the vcan test VM and pass only if it reports success (docs/VCAN.md).
#
#   tests/vcan/run_vm.sh [-t TIMEOUT_S] [-l CONSOLE_LOG] OUT_DIR
#
# OUT_DIR is build_vm.sh's -o directory (holds initrd.gz and the vmlinuz link). QEMU runs
# without KVM (TCG) unless ADCS_VM_ACCEL is set (e.g. kvm). Exit status: 0 only if the
# console shows "VCAN-RESULT: PASS"; 1 on "VCAN-RESULT: FAIL ...", on no result line, or
# when the VM did not finish within TIMEOUT_S (default 300).
set -euo pipefail

timeout_s=300
log=
while getopts "t:l:" opt; do
  case $opt in
    t) timeout_s=$OPTARG ;;
    l) log=$OPTARG ;;
    *) echo "usage: run_vm.sh [-t TIMEOUT_S] [-l CONSOLE_LOG] OUT_DIR" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -eq 1 ] || { echo "usage: run_vm.sh [-t TIMEOUT_S] [-l CONSOLE_LOG] OUT_DIR" >&2; exit 2; }
dir=$1
log=${log:-$dir/console.log}
command -v qemu-system-x86_64 >/dev/null || { echo "run_vm.sh: install qemu-system-x86" >&2; exit 1; }
for f in vmlinuz initrd.gz; do
  [ -e "$dir/$f" ] || { echo "run_vm.sh: $dir/$f missing: run build_vm.sh first" >&2; exit 1; }
done

start=$EPOCHREALTIME
set +e
timeout --kill-after=10 "$timeout_s" qemu-system-x86_64 \
  -machine pc -accel "${ADCS_VM_ACCEL:-tcg}" -m 1024 -smp 1 -nographic -no-reboot -nic none \
  -kernel "$dir/vmlinuz" -initrd "$dir/initrd.gz" \
  -append "console=ttyS0 quiet panic=-1" </dev/null 2>&1 | tr -d '\r' | tee "$log"
qemu_rc=${PIPESTATUS[0]}
set -e
elapsed=$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }')
echo "run_vm.sh: VM wall time ${elapsed} s (qemu exit $qemu_rc)"
if grep -aq '^VCAN-RESULT: PASS' "$log"; then
  exit 0
fi
if [ "$qemu_rc" -eq 124 ] || [ "$qemu_rc" -eq 137 ]; then
  echo "run_vm.sh: FAIL: VM timed out after ${timeout_s} s" >&2
elif grep -aq '^VCAN-RESULT: FAIL' "$log"; then
  echo "run_vm.sh: FAIL: $(grep -a '^VCAN-RESULT: FAIL' "$log" | head -n1)" >&2
else
  echo "run_vm.sh: FAIL: the VM printed no VCAN-RESULT line" >&2
fi
exit 1
