adcs_unit_test(sunsensor_test
  SOURCES
    six_face_test.cpp
    tilted_cell_test.cpp
    panel_angle_test.cpp
    albedo_test.cpp
  LIBS adcs_est_sunsensor adcs_sim_devices adcs_sim_env)
# The truth albedo sums are long loops: optimise in Debug too (sanitisers stay on).
target_compile_options(sunsensor_test PRIVATE $<$<CONFIG:Debug>:-O1>)
adcs_unit_test(sensor_driver_test SOURCES sensor_driver_test.cpp
  LIBS adcs_drivers_float adcs_sim_devices)
