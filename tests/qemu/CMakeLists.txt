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
# SGP4 on ADCS2 under QEMU vs the host build of the same source (tests/target/models), <= 1e-6 km.
add_executable(sgp4_check_host ${PROJECT_SOURCE_DIR}/tests/target/models/sgp4_host.cpp
               ${PROJECT_SOURCE_DIR}/tests/target/models/sgp4_cases.cpp)
adcs_host_flags(sgp4_check_host)
target_link_libraries(sgp4_check_host PRIVATE adcs_est_sgp4 adcs_hal_host)
add_test(NAME qemu.adcs2.sgp4_matches_host
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/sgp4_qemu_check.sh
                 ${_b}/adcs2/tests/target/sgp4_check.elf $<TARGET_FILE:sgp4_check_host>)
