# Board-side checks that must FAIL: images built on demand by scripts/target_tests.sh
# (EXCLUDE_FROM_ALL), each replacing one self-test with a rule-breaking version.
# Each image links the board app plus the negative source in place of selftest_core's
# selftest_fixed_point (the selftests are then the negative one only).
include(AdcsImage)
set(_app adcs_fw_adcs1)
set(_main ${PROJECT_SOURCE_DIR}/tests/target/negative/main_negative.cpp)
if(ADCS_BOARD STREQUAL "adcs2")
  set(_app adcs_fw_adcs2)
endif()
foreach(neg uses_new uses_float fails_selftest)
  adcs_board_image(neg_${neg} EXCLUDE_FROM_ALL SOURCES negative/${neg}.cpp ${_main} LIBS ${_app})
endforeach()

# SGP4 host-vs-board check (ADCS2 only; ADCS1 has no float): scripts/sgp4_qemu_check.sh runs
# it under QEMU and compares with the host build of the same source (tests/qemu).
if(ADCS_BOARD STREQUAL "adcs2")
  adcs_board_image(sgp4_check SOURCES models/sgp4_target.cpp models/sgp4_cases.cpp LIBS adcs_est_sgp4)
endif()
