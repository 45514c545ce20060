# Device models behind the HAL for the host simulator (host only, double precision):
# magnetometers (HMC6343 protocol), analog gyros, photodiodes / tilted cells / panels, face
# thermal nodes, magnetorquers + H-bridges (shared by both boards), I2C bus, ADC, EEPROM,
# NOR flash, watchdog, and SimBoard which bundles one board's HAL objects. docs/DEVICES.md.
add_library(adcs_sim_devices STATIC
  coil_field.cpp
  coil_model.cpp
  sim_actuators.cpp
  magnetometer_model.cpp
  hmc6343.cpp
  sim_i2c.cpp
  gyro_model.cpp
  sim_adc.cpp
  face_thermal.cpp
  sun_sensors.cpp
  sim_eeprom.cpp
  sim_flash.cpp
  sim_board.cpp
)
adcs_host_flags(adcs_sim_devices)
target_include_directories(adcs_sim_devices PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(adcs_sim_devices PUBLIC adcs_common Eigen3::Eigen)
# Inner loop of the simulator (a magnetometer read must stay well below 1 us): optimise in
# Debug too, as adcs_sim_truth does.
target_compile_options(adcs_sim_devices PRIVATE $<$<CONFIG:Debug>:-O2>)
