adcs_unit_test(drivers_test
  SOURCES hmc6343_test.cpp mag_voter_test.cpp hbridge_test.cpp
  LIBS adcs_drivers adcs_bdot)
