# Tests on a real Linux vcan0 inside a QEMU x86-64 VM (TCG), for build machines whose
# kernel has no CAN (docs/VCAN.md). Label "vm"; the kernel package is downloaded once
# and cached under <repo>/build/vm. Needs qemu-system-x86, busybox-static, cpio, can-utils.
set(_vcan ${CMAKE_CURRENT_SOURCE_DIR})
set(_vm_out ${CMAKE_CURRENT_BINARY_DIR})

add_test(NAME vcan.vm.socketcan
         COMMAND ${_vcan}/vm_test.sh ${_vm_out}/socketcan
                 -s ${_vcan}/vm_roundtrip.sh -s ${_vcan}/vm_socketcan_gtest.sh
                 $<TARGET_FILE:can_backends_test>)
add_test(NAME vcan.vm.harness_fails_on_failure
         COMMAND ${_vcan}/vm_harness_selfcheck.sh ${_vm_out}/selfcheck)
set_tests_properties(vcan.vm.socketcan vcan.vm.harness_fails_on_failure PROPERTIES
                     TIMEOUT 900 LABELS vm RESOURCE_LOCK vcan_vm)

# Issue E: host-built node + ground tool on vcan0 for CSP v1 and v2, candump capture decoded
# by cfp_check, malformed frames + cangen flood, ping afterwards (vm_ground.sh).
add_test(NAME vcan.vm.ground
         COMMAND ${_vcan}/vm_test.sh ${_vm_out}/ground -s ${_vcan}/vm_ground.sh
                 $<TARGET_FILE:adcs_node> $<TARGET_FILE:adcs_ground> $<TARGET_FILE:cfp_check>
                 /usr/bin/cangen)
set_tests_properties(vcan.vm.ground PROPERTIES TIMEOUT 900 LABELS vm RESOURCE_LOCK vcan_vm)
