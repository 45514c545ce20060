# Sun ephemeris (Astronomical Almanac low precision) and Earth shadow models
# (cylindrical, conical with illuminated fraction). See README.md.
adcs_flight_library(adcs_est_sun
  sun.cpp
  eclipse_instantiate.cpp)
target_link_libraries(adcs_est_sun PUBLIC adcs_est_frames adcs_est_time adcs_common)
