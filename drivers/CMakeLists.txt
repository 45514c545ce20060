# Device drivers against hal/ interfaces only (issue D: magnetometer, dual-unit voting,
# H-bridges, arbitration). Integer only: the ADCS1 image links them unchanged; the float unit
# conversions in magnetometer/mag_units.hpp are inline and used by ADCS2 only.
adcs_flight_library(adcs_drivers
  magnetometer/hmc6343.cpp
  magnetometer/mag_voter.cpp
  hbridge/hbridge.cpp
)
target_link_libraries(adcs_drivers PUBLIC adcs_common adcs_hal)
# ADCS2-only float drivers (issue G): analog gyros and the side-panel sun sensors on the ADC.
adcs_flight_library(adcs_drivers_float gyro/analog_gyro.cpp sunsensor/sun_panels.cpp)
target_link_libraries(adcs_drivers_float PUBLIC adcs_common adcs_hal)
