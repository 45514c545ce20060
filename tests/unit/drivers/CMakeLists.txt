adcs_unit_test(drivers_test
  SOURCES hmc6343_test.cpp mag_voter_test.cpp hbridge_test.cpp
  LIBS adcs_drivers adcs_bdot)
adcs_unit_test(detumble_app_test
  SOURCES detumble_app_test.cpp
  LIBS adcs_fw_adcs1 adcs_fw_adcs2)
# The same applications on host_sim's device models (protocol and timing match).
adcs_unit_test(sim_board_app_test
  SOURCES sim_board_app_test.cpp
  LIBS adcs_fw_adcs1 adcs_fw_adcs2 adcs_sim_devices)
