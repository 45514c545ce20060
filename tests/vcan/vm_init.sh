#!/bin/sh
# /init of the vcan test VM (built by tests/vcan/build_vm.sh). Prints exactly one
# "VCAN-RESULT: PASS" or "VCAN-RESULT: FAIL <reason>" line, then powers the VM off.
export PATH=/opt/bin:/bin:/sbin:/usr/bin:/usr/sbin
export LD_LIBRARY_PATH=/lib/x86_64-linux-gnu:/usr/lib/x86_64-linux-gnu
/bin/busybox --install -s

result() {
  echo "VCAN-RESULT: $*"
  sync
  poweroff -f
  sleep 10
}

mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
mount -t tmpfs tmpfs /tmp
echo "VCAN: kernel $(uname -r)"
for m in can can-raw can-dev vcan; do
  insmod "/lib/modules/can/$m.ko" || result FAIL "insmod $m"
done
/opt/bin/ip link set lo up || result FAIL "ip link set lo up"
/opt/bin/ip link add dev vcan0 type vcan || result FAIL "ip link add vcan0 type vcan"
/opt/bin/ip link set up vcan0 || result FAIL "ip link set up vcan0"
echo "VCAN: vcan0 up; running /test.sh"
cd /tmp || result FAIL "no /tmp"
sh /test.sh
rc=$?
if [ "$rc" -eq 0 ]; then result PASS; else result FAIL "test script exited $rc"; fi
