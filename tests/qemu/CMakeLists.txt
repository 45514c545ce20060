# Board images under QEMU and the mechanical flight rules, run by the host ctest so that
# `./adcs test` ends with one summary. The images come from build/adcs1 and build/adcs2
# (./adcs test builds them first); a missing image fails these tests.
set(_chk ${PROJECT_SOURCE_DIR}/scripts/target_check.sh)
set(_b ${PROJECT_SOURCE_DIR}/build)
foreach(board adcs1 adcs2)
  set(_elf ${_b}/${board}/firmware/${board}.elf)
  add_test(NAME qemu.${board}.selftest COMMAND ${_chk} selftest ${board} ${_elf})
  add_test(NAME qemu.${board}.run_3s COMMAND ${_chk} run ${board} ${_elf} 3 30)
  add_test(NAME image.${board}.size COMMAND ${_chk} size ${board} ${_elf})
  add_test(NAME image.${board}.refuses_new
           COMMAND ${_chk} must-fail-link ${_b}/${board} neg_uses_new "heap use")
  add_test(NAME qemu.${board}.failing_selftest_fails
           COMMAND ${_chk} must-fail-run ${board} ${_b}/${board}/tests/target/neg_fails_selftest.elf)
  set_tests_properties(qemu.${board}.failing_selftest_fails PROPERTIES DEPENDS image.${board}.build_negative)
  add_test(NAME image.${board}.build_negative COMMAND ${CMAKE_COMMAND} --build ${_b}/${board} --target neg_fails_selftest)
  set_tests_properties(image.${board}.refuses_new image.${board}.build_negative PROPERTIES RESOURCE_LOCK build_${board})
endforeach()
add_test(NAME image.adcs1.refuses_float
         COMMAND ${_chk} must-fail-link ${_b}/adcs1 neg_uses_float "floating point on ADCS1")
set_tests_properties(image.adcs1.refuses_float PROPERTIES RESOURCE_LOCK build_adcs1)
