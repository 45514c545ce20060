# tests for control/pointing (issue H): references against independent numbers, controller
# properties, rate guard, and a closed loop on the true state (pointing_sim.hpp).
adcs_unit_test(pointing_test
  SOURCES
    nadir_test.cpp
    ground_station_test.cpp
    sun_inertial_test.cpp
    controller_test.cpp
    closed_loop_test.cpp
    lqr_test.cpp
    slew_test.cpp
    slew_reference_test.cpp
  LIBS adcs_pointing)
# PointingTask gating (firmware/adcs2/pointing_task.hpp) with the real EstimationTask.
adcs_unit_test(pointing_task_test SOURCES pointing_task_test.cpp lqr_schedule_test.cpp LIBS adcs_fw_adcs2)
