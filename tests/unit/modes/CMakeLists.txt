adcs_unit_test(modes_test
  SOURCES
    mode_machine_test.cpp
    param_store_test.cpp
    sha256_test.cpp
    tc_auth_test.cpp
    fdi_test.cpp
  LIBS adcs_modes adcs_est_sgp4)  # sgp4: the strict TLE parse of the TLE-record test
# The coil working set on the outputs (supervisor, mode core, ADCS1 application on fakes).
adcs_unit_test(coil_mask_test SOURCES coil_mask_test.cpp LIBS adcs_fw_adcs1)
target_include_directories(coil_mask_test PRIVATE ${PROJECT_SOURCE_DIR})
