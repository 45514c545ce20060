# Device models of the host simulator (host_sim/devices, docs/DEVICES.md).
adcs_unit_test(sim_devices_test
  SOURCES coil_test.cpp actuators_test.cpp magnetometer_test.cpp hmc6343_test.cpp gyro_test.cpp
          sun_sensors_test.cpp memory_test.cpp board_test.cpp
  LIBS adcs_sim_devices)

# Output scaling of control/bdot against the H-bridge model: a duty command means the same
# coil voltage and dipole on both sides (separate binary: links the flight B-dot library).
adcs_unit_test(sim_devices_bdot_test SOURCES bdot_consistency_test.cpp LIBS adcs_sim_devices adcs_bdot)

# Timing of the hot paths (prints ns per call; not a test).
add_executable(sim_devices_bench bench_main.cpp)
adcs_host_flags(sim_devices_bench)
target_link_libraries(sim_devices_bench PRIVATE adcs_sim_devices)
