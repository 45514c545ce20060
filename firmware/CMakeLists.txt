# Firmware composition: scheduler, board applications, self-tests; on the boards also the
# images (adcs1.elf / adcs2.elf) with the mechanical flight-rule checks.
adcs_flight_library(adcs_fw_common
  common/scheduler.hpp common/board_app.cpp common/selftest.cpp common/selftest_core.cpp
  common/qemu_boot.cpp common/mode_core.cpp)
target_link_libraries(adcs_fw_common PUBLIC adcs_common adcs_hal adcs_modes adcs_drivers)

# Telecommand target over the mode core (issue F): what modes::TcDispatcher acts on in an app.
adcs_flight_library(adcs_fw_tc_target common/app_tc_target.cpp)
target_link_libraries(adcs_fw_tc_target PUBLIC adcs_fw_common adcs_tc_dispatch adcs_est_sgp4)

adcs_flight_library(adcs_fw_selftest_float common/selftest_float.cpp)
target_link_libraries(adcs_fw_selftest_float PUBLIC adcs_fw_common)

adcs_flight_library(adcs_fw_adcs1 adcs1/adcs1_app.cpp)
target_link_libraries(adcs_fw_adcs1 PUBLIC adcs_fw_common adcs_drivers adcs_bdot)
adcs_flight_library(adcs_fw_adcs2 adcs2/adcs2_app.cpp adcs2/estimation_task.cpp adcs2/pointing_task.cpp adcs2/lqr_schedule.cpp
                    adcs2/sensor_diag.cpp)
target_link_libraries(adcs_fw_adcs2 PUBLIC adcs_fw_common adcs_drivers adcs_bdot adcs_pointing
  adcs_drivers_float adcs_est_attitude adcs_est_sgp4 adcs_est_igrf adcs_est_sun adcs_est_sunsensor adcs_est_frames adcs_est_time)

if(NOT ADCS_BOARD STREQUAL "host")
  include(AdcsImage)
  if(ADCS_BOARD STREQUAL "adcs1")
    adcs_board_image(adcs1 SOURCES adcs1/main_cortexm.cpp LIBS adcs_fw_adcs1)
  else()
    adcs_board_image(adcs2 SOURCES adcs2/main_cortexm.cpp LIBS adcs_fw_adcs2 adcs_fw_selftest_float)
  endif()
endif()
