# SGP4 near-Earth propagator and strict TLE parser (flight code; see README.md).
adcs_flight_library(adcs_est_sgp4
  tle.cpp
  tle_fields.cpp
  tle_epoch.cpp
  sgp4_init.cpp
  sgp4_propagate.cpp
)
target_link_libraries(adcs_est_sgp4 PUBLIC adcs_common)
