# In-VM test (tests/vcan/build_vm.sh): the SocketCAN backend on a real vcan0, via the
# can_backends_test gtest binary (its SocketCan* tests skip on kernels without vcan0, so
# inside the VM a skipped test is a failure).
echo "== SocketCAN backend (can_backends_test) on vcan0"
can_backends_test --gtest_filter='SocketCanVcan.*:SocketCanHost.OpenFailsForMissingInterface' \
  >/tmp/gtest.txt 2>&1
rc=$?
cat /tmp/gtest.txt
[ "$rc" -eq 0 ] || { echo "gtest exited $rc"; exit 1; }
if grep -q '^\[  SKIPPED \]' /tmp/gtest.txt; then echo "tests were skipped in the VM"; exit 1; fi
grep -q '^\[  PASSED  \] [1-9]' /tmp/gtest.txt || { echo "no test passed"; exit 1; }
