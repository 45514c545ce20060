# Device models of the host simulator (host_sim/devices, docs/DEVICES.md).
adcs_unit_test(sim_devices_test
  SOURCES coil_test.cpp actuators_test.cpp magnetometer_test.cpp hmc6343_test.cpp gyro_test.cpp
          sun_sensors_test.cpp memory_test.cpp board_test.cpp
  LIBS adcs_sim_devices)
