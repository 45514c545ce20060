adcs_unit_test(modes_test
  SOURCES
    mode_machine_test.cpp
  LIBS adcs_modes)
