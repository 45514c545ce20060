adcs_unit_test(firmware_test SOURCES firmware_test.cpp
  LIBS adcs_fw_adcs1 adcs_fw_adcs2 adcs_fw_selftest_float)
# The board mode core (issue F) with synthetic samples.
adcs_unit_test(mode_core_test SOURCES mode_core_test.cpp LIBS adcs_fw_common)
# ADCS2 DIAGNOSTICS gyro and sun-panel checks (issue F deliverable 4).
adcs_unit_test(sensor_diag_test SOURCES sensor_diag_test.cpp LIBS adcs_fw_adcs2)
# ADCS_TLE persisted and applied on ADCS2, commanded reboots and the reset-storm guard (issue F).
adcs_unit_test(tle_persist_test SOURCES tle_persist_test.cpp LIBS adcs_fw_adcs2 adcs_fw_tc_target)
target_include_directories(tle_persist_test PRIVATE ${PROJECT_SOURCE_DIR})
# fw::AppTcTarget is polymorphic and built without RTTI (flight): no vptr checks on it here.
target_compile_options(tle_persist_test PRIVATE -fno-sanitize=vptr)
