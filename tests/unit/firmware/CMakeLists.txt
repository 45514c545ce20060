adcs_unit_test(firmware_test SOURCES firmware_test.cpp
  LIBS adcs_fw_adcs1 adcs_fw_adcs2 adcs_fw_selftest_float)
