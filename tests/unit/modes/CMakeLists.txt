adcs_unit_test(modes_test
  SOURCES
    mode_machine_test.cpp
    param_store_test.cpp
    sha256_test.cpp
    tc_auth_test.cpp
    fdi_test.cpp
  LIBS adcs_modes)
